#include "illum/io/obj_reader.h"

#include "illum/util/file_text.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <stb_image.h>
#include <tbb/parallel_for.h>
#include <tiny_obj_loader.h>

namespace illum {

namespace {

// ---------------------------------------------------------------------------------------
// OBJ text, parsed in chunks of whole lines in parallel.

// Corner indices, 0-based; absent vt or vn are kMissing. 32 bits: the corner arrays are the
// parser's biggest (3 per corner).
using Index = std::int32_t;
constexpr Index kMissing = std::numeric_limits<Index>::min();
constexpr std::int64_t kMaxIndex = std::numeric_limits<Index>::max();

struct ParseError {
    const char* at = nullptr;
    std::string message;
};

struct Chunk {
    const char* begin = nullptr;
    const char* end = nullptr;
    std::vector<float> v, vt, vn;
    std::vector<Index> corners;  // v, vt, vn per corner
    /// Negative (relative) indices: (position in `corners`, position among the chunk's own
    /// elements), made absolute once the counts of the chunks before are known.
    std::vector<std::pair<std::size_t, std::int64_t>> relative;
    std::vector<std::uint32_t> faceSize;
    std::vector<std::uint32_t> faceAt;  // offset of the face's line from `begin`
    std::size_t lines = 0;
    std::vector<std::pair<std::size_t, std::string>> usemtl;  // (local face, name)
    std::vector<const char*> usemtlAt;                        // each one's line
    std::vector<std::pair<const char*, std::string>> mtllib;
    std::map<std::string, std::pair<const char*, std::size_t>> ignored;  // keyword → first, count
    std::optional<ParseError> error;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

void skipSpaces(const char*& p, const char* end) {
    while (p < end && isSpace(*p)) ++p;
}

bool atLineEnd(const char* p, const char* end) { return p >= end || *p == '\n' || *p == '#'; }

std::string_view word(const char*& p, const char* end) {
    const char* start = p;
    while (p < end && !isSpace(*p) && *p != '\n') ++p;
    return {start, static_cast<std::size_t>(p - start)};
}

// The rest of the line, trimmed (names of materials and libraries may contain spaces).
std::string restOfLine(const char*& p, const char* end) {
    skipSpaces(p, end);
    const char* start = p;
    while (p < end && *p != '\n') ++p;
    const char* last = p;
    while (last > start && isSpace(last[-1])) --last;
    return {start, static_cast<std::size_t>(last - start)};
}

bool parseFloat(const char*& p, const char* end, float& out, Chunk& chunk) {
    skipSpaces(p, end);
    const char* start = p;
    if (p < end && *p == '+') ++p;  // from_chars takes no '+'
    const auto [next, ec] = std::from_chars(p, end, out);
    if (ec != std::errc() || (next < end && !isSpace(*next) && *next != '\n' && *next != '#')) {
        if (!chunk.error) chunk.error = ParseError{start, "expected a number"};
        return false;
    }
    if (!std::isfinite(out)) {
        if (!chunk.error) chunk.error = ParseError{start, "the number must be finite"};
        return false;
    }
    p = next;
    return true;
}

// Reads `count` numbers (and ignores up to `optional` more, e.g. vt's w or v's colour).
bool parseFloats(const char*& p, const char* end, int count, int optional, std::vector<float>& out,
                 Chunk& chunk) {
    for (int i = 0; i < count; ++i) {
        float f = 0.0f;
        if (!parseFloat(p, end, f, chunk)) return false;
        out.push_back(f);
    }
    for (int i = 0; i < optional; ++i) {
        skipSpaces(p, end);
        if (atLineEnd(p, end)) break;
        float f = 0.0f;
        if (!parseFloat(p, end, f, chunk)) return false;
    }
    skipSpaces(p, end);
    if (!atLineEnd(p, end)) {
        if (!chunk.error) chunk.error = ParseError{p, "unexpected text after the numbers"};
        return false;
    }
    return true;
}

// One index of a face corner: 1-based, or negative counting back from the newest.
// `slot` is 0, 1 or 2 for v, vt or vn.
bool parseIndex(const char*& p, const char* end, std::size_t localCount, std::size_t slot,
                Index& out, Chunk& chunk) {
    const char* start = p;
    std::int64_t raw = 0;
    const auto [next, ec] = std::from_chars(p, end, raw);
    if (ec != std::errc()) {
        static constexpr const char* kExpected[3] = {"expected a vertex index",
                                                     "expected a texture coordinate index",
                                                     "expected a normal index"};
        if (!chunk.error) chunk.error = ParseError{start, kExpected[slot]};
        return false;
    }
    if (raw == 0) {
        if (!chunk.error) chunk.error = ParseError{start, "OBJ indices start at 1; 0 is invalid"};
        return false;
    }
    if (raw > kMaxIndex || raw < -kMaxIndex) {
        if (!chunk.error)
            chunk.error = ParseError{start,
                                     "index out of range (illum reads up to 2,147,483,647 "
                                     "of each)"};
        return false;
    }
    if (raw > 0) {
        out = static_cast<Index>(raw - 1);
    } else {
        // Resolved after all chunks are parsed; the corner that receives it is the next one
        // stored.
        chunk.relative.emplace_back(chunk.corners.size() + slot,
                                    static_cast<std::int64_t>(localCount) + raw);
        out = 0;
    }
    p = next;
    return true;
}

bool parseFace(const char*& p, const char* end, const char* lineStart, Chunk& chunk) {
    std::uint32_t corners = 0;
    for (;;) {
        skipSpaces(p, end);
        if (atLineEnd(p, end)) break;
        Index v = kMissing, vt = kMissing, vn = kMissing;
        if (!parseIndex(p, end, chunk.v.size() / 3, 0, v, chunk)) return false;
        if (p < end && *p == '/') {
            ++p;
            if (p < end && *p != '/') {
                if (!parseIndex(p, end, chunk.vt.size() / 2, 1, vt, chunk)) return false;
            }
            if (p < end && *p == '/') {
                ++p;
                if (!parseIndex(p, end, chunk.vn.size() / 3, 2, vn, chunk)) return false;
            }
        }
        if (p < end && !isSpace(*p) && *p != '\n' && *p != '#') {
            if (!chunk.error)
                chunk.error =
                    ParseError{p, "malformed face corner (expected v, v/vt, v//vn or v/vt/vn)"};
            return false;
        }
        chunk.corners.insert(chunk.corners.end(), {v, vt, vn});
        ++corners;
    }
    if (corners < 3) {
        if (!chunk.error)
            chunk.error = ParseError{lineStart, fmt::format("a face needs at least 3 corners "
                                                            "(got {})",
                                                            corners)};
        return false;
    }
    chunk.faceSize.push_back(corners);
    chunk.faceAt.push_back(static_cast<std::uint32_t>(lineStart - chunk.begin));
    return true;
}

// vt u [v [w]]: v defaults to 0, w is ignored.
void parseTexcoord(const char*& p, const char* end, Chunk& chunk) {
    float u = 0.0f, v = 0.0f;
    if (!parseFloat(p, end, u, chunk)) return;
    skipSpaces(p, end);
    if (!atLineEnd(p, end) && !parseFloat(p, end, v, chunk)) return;
    chunk.vt.push_back(u);
    chunk.vt.push_back(v);
    std::vector<float> w;
    parseFloats(p, end, 0, 1, w, chunk);
}

void parseChunk(Chunk& chunk) {
    const char* p = chunk.begin;
    const char* end = chunk.end;
    while (p < end && !chunk.error) {
        const char* lineStart = p;
        skipSpaces(p, end);
        if (!atLineEnd(p, end)) {
            const std::string_view key = word(p, end);
            if (key == "v") {
                parseFloats(p, end, 3, 4, chunk.v, chunk);  // w or r g b ignored
            } else if (key == "vn") {
                parseFloats(p, end, 3, 0, chunk.vn, chunk);
            } else if (key == "vt") {
                parseTexcoord(p, end, chunk);
            } else if (key == "f") {
                parseFace(p, end, lineStart, chunk);
            } else if (key == "usemtl") {
                chunk.usemtlAt.push_back(lineStart);
                chunk.usemtl.emplace_back(chunk.faceSize.size(), restOfLine(p, end));
            } else if (key == "mtllib") {
                chunk.mtllib.emplace_back(lineStart, restOfLine(p, end));
            } else if (key == "o" || key == "g" || key == "s") {
                // Object and group names and smoothing groups: not needed (normals come from
                // the file or the crease angle).
            } else {
                auto [it, added] = chunk.ignored.try_emplace(std::string(key), lineStart, 0);
                ++it->second.second;
            }
        }
        while (p < end && *p != '\n') ++p;
        if (p < end) ++p;
        ++chunk.lines;
    }
}

int columnOf(const char* begin, const char* at) {
    const char* lineStart = at;
    while (lineStart > begin && lineStart[-1] != '\n') --lineStart;
    return 1 + static_cast<int>(at - lineStart);
}

// Positions in the file from pointers into it, through the chunks' line counts (counting
// from the file's start would read all of it again).
class Positions {
  public:
    Positions(const std::string& name, const std::vector<Chunk>& chunks)
        : name_(name), chunks_(chunks), firstLine_(chunks.size() + 1, 1) {
        for (std::size_t i = 0; i < chunks.size(); ++i)
            firstLine_[i + 1] = firstLine_[i] + chunks[i].lines;
    }
    SourceLocation at(const char* p, bool column = true) const {
        // The chunk holding p: the last whose begin is at or before it.
        const auto it = std::upper_bound(chunks_.begin(), chunks_.end(), p,
                                         [](const char* q, const Chunk& c) { return q < c.begin; });
        if (it == chunks_.begin()) return {name_, 0, 0};
        const auto i = static_cast<std::size_t>(it - chunks_.begin()) - 1;
        const Chunk& c = chunks_[i];
        const auto line = firstLine_[i] + static_cast<std::size_t>(std::count(c.begin, p, '\n'));
        return {name_, static_cast<int>(line), column ? columnOf(c.begin, p) : 0};
    }

  private:
    const std::string& name_;
    const std::vector<Chunk>& chunks_;
    std::vector<std::size_t> firstLine_;
};

// The column of corner `corner` (0-based) on the face line at `faceAt`, for range errors.
const char* cornerAt(const char* faceAt, const char* end, std::size_t corner) {
    const char* p = faceAt;
    skipSpaces(p, end);
    word(p, end);  // "f"
    for (std::size_t i = 0;; ++i) {
        skipSpaces(p, end);
        if (i == corner || atLineEnd(p, end)) return p;
        word(p, end);
    }
}

struct Memory {
    const char* data = nullptr;
    std::size_t size = 0;
};

// The file mapped read-only (unmapped when it goes).
class MappedFile {
  public:
    explicit MappedFile(const std::string& path) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0)
            throw Error(SourceLocation{path, 0, 0},
                        fmt::format("cannot open the OBJ file: {}", std::strerror(errno)));
        struct stat st {};
        if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd_);
            throw Error(SourceLocation{path, 0, 0}, "not a regular file");
        }
        size_ = static_cast<std::size_t>(st.st_size);
        if (size_ > 0) {
            void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
            if (m == MAP_FAILED) {
                ::close(fd_);
                throw Error(SourceLocation{path, 0, 0}, "cannot map the OBJ file");
            }
            data_ = static_cast<const char*>(m);
            ::madvise(m, size_, MADV_SEQUENTIAL);
        }
    }
    ~MappedFile() {
        if (data_) ::munmap(const_cast<char*>(data_), size_);
        if (fd_ >= 0) ::close(fd_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    Memory memory() const { return {data_, size_}; }

  private:
    int fd_ = -1;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
};

// ---------------------------------------------------------------------------------------
// MTL, through tinyobjloader, onto the lecture's model.

struct MtlLine {
    int line = 0;
    std::string key;
};

// Which keys each material of an MTL file sets, with their lines (tinyobjloader keeps no
// positions, and its defaults do not tell "absent" from "zero").
struct MtlScan {
    std::vector<MtlLine> stray;                     ///< keys before the first newmtl
    std::vector<std::vector<MtlLine>> perMaterial;  ///< by newmtl, in order (as tinyobjloader)
};

MtlScan scanMtl(const std::string& text, std::vector<std::pair<int, std::string>>& newmtl) {
    MtlScan scan;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string key;
        if (!(words >> key) || key[0] == '#') continue;
        if (key == "newmtl") {
            std::string name;
            std::getline(words >> std::ws, name);
            while (!name.empty() && isSpace(name.back())) name.pop_back();
            newmtl.emplace_back(number, name);
            scan.perMaterial.emplace_back();
            continue;
        }
        (scan.perMaterial.empty() ? scan.stray : scan.perMaterial.back()).push_back({number, key});
    }
    return scan;
}

// tinyobjloader reads floats; the double the file wrote (0.4, not 0.4000000059604645).
double exact(tinyobj::real_t f) {
    const std::string text = fmt::format("{}", f);
    double d = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), d);
    return d;
}

Rgb rgbOf(const tinyobj::real_t* c) { return {exact(c[0]), exact(c[1]), exact(c[2])}; }

const std::set<std::string>& supportedMtlKeys() {
    static const std::set<std::string> keys = {"Ka",     "Kd",     "Ks",     "Ke",   "Ns",
                                               "Ni",     "d",      "Tr",     "Tf",   "illum",
                                               "map_Ka", "map_Kd", "map_Ks", "map_d"};
    return keys;
}

}  // namespace

namespace {

// A key that changes when the file does.
std::string fileKey(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
    return fmt::format("{}|{}|{}", std::filesystem::weakly_canonical(path, ec).string(), size,
                       time);
}

template <typename T, typename Load>
std::shared_ptr<const T> cached(const std::string& path, Load&& load) {
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const T>> cache;
    const std::string key = fileKey(path);
    {
        const std::lock_guard lock(mutex);
        if (auto hit = cache[key].lock()) return hit;
    }
    std::shared_ptr<const T> loaded = load();
    const std::lock_guard lock(mutex);
    cache[key] = loaded;
    return loaded;
}

std::shared_ptr<const Texture> readTexture(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels)
        throw Error(SourceLocation{path, 0, 0},
                    fmt::format("cannot read the texture: {}", stbi_failure_reason()));
    auto texture = std::make_shared<Texture>();
    texture->width = width;
    texture->height = height;
    texture->hasAlpha = channels == 2 || channels == 4;
    texture->path = path;
    texture->texels.assign(pixels, pixels + 4 * static_cast<std::size_t>(width) * height);
    stbi_image_free(pixels);
    return texture;
}

}  // namespace

std::shared_ptr<const Texture> loadTexture(const std::string& path) {
    return cached<Texture>(path, [&] { return readTexture(path); });
}

void readMtlString(const std::string& text, const std::string& name, const std::string& folder,
                   std::vector<ObjMaterial>& materials, std::vector<Warning>& warnings) {
    std::map<std::string, int> index;
    std::vector<tinyobj::material_t> parsed;
    std::istringstream in(text);
    std::string warn, err;
    tinyobj::LoadMtl(&index, &parsed, &in, &warn, &err);
    if (!err.empty()) throw Error(SourceLocation{name, 0, 0}, err);
    std::vector<std::pair<int, std::string>> newmtl;
    const auto keys = scanMtl(text, newmtl);
    const std::size_t firstWarning = warnings.size();
    const auto warnAt = [&](int line, std::string message) {
        warnings.push_back({SourceLocation{name, line, 0}, std::move(message)});
    };
    if (!keys.stray.empty())
        warnAt(keys.stray.front().line, "values before the first newmtl are ignored");

    for (std::size_t i = 0; i < parsed.size() && i < newmtl.size(); ++i) {
        const tinyobj::material_t& t = parsed[i];
        ObjMaterial out;
        out.name = t.name;
        out.where = {name, newmtl[i].first, 0};
        const std::vector<MtlLine>& lines = keys.perMaterial[i];
        const auto lineOfKey = [&](const char* key) {
            for (const MtlLine& l : lines)
                if (l.key == key) return l.line;
            return 0;
        };
        const auto has = [&](const char* key) { return lineOfKey(key) > 0; };
        for (const MtlLine& l : lines) {
            if (!supportedMtlKeys().count(l.key))
                warnAt(l.line, fmt::format("'{}' is not supported by illum; ignored", l.key));
        }

        // The lecture's coefficients times the colours: MTL's Kd is kd·Od. We keep the
        // colour in Od and Os with kd = 1, ks = 1, ka = 1 (× Ka/Kd, below) so that the
        // product is exactly the file's value.
        Material& m = out.material;
        const Rgb kd = has("Kd") ? rgbOf(t.diffuse) : Rgb(0.8);
        const Rgb ks = has("Ks") ? rgbOf(t.specular) : Rgb(0.0);
        m.diffuse = Rgb(1.0);
        m.diffuseColor = kd;
        // Ka is ka·Od: with Od = Kd, ka = Ka/Kd per channel (Ka where Kd is 0, Od then 1).
        const Rgb ka = has("Ka") ? rgbOf(t.ambient) : kd;
        m.ambient = Rgb(kd.r > 0 ? ka.r / kd.r : ka.r, kd.g > 0 ? ka.g / kd.g : ka.g,
                        kd.b > 0 ? ka.b / kd.b : ka.b);
        if (kd.r == 0 || kd.g == 0 || kd.b == 0) {
            // Od of 0 would also zero the ambient channel: keep ka·Od = Ka there.
            for (int c = 0; c < 3; ++c)
                if (kd[c] == 0) m.ambient[c] = 0.0;
        }
        m.specular = Rgb(1.0);
        m.specularColor = ks;
        m.shininess = Rgb(has("Ns") ? std::max(exact(t.shininess), 0.0) : 10.0);
        if (has("Ke")) m.emission = glm::max(rgbOf(t.emission), Rgb(0.0));
        if (has("Ni")) m.ior = t.ior > 0 ? exact(t.ior) : 1.0;
        // tinyobjloader folds Tr into dissolve as 1 − Tr.
        const double d = std::clamp(exact(t.dissolve), 0.0, 1.0);
        const bool transparent = (has("d") || has("Tr")) && d < 1.0;
        const Rgb tf = has("Tf") ? glm::max(rgbOf(t.transmittance), Rgb(0.0)) : Rgb(1.0);
        const int illumLine = lineOfKey("illum");
        const int model = illumLine > 0 ? t.illum : 2;
        switch (model) {
            case 0:  // colour only: Kd, unlit
                m.emission = kd;
                m.ambient = m.diffuse = m.specular = Rgb(0.0);
                break;
            case 1:  // ambient + Lambert, no highlight
                m.specular = Rgb(0.0);
                break;
            case 2:  // + highlight (the scene's specular model; Blinn in an OBJ's own scene)
                break;
            case 3:  // + ray-traced reflection, weighted by Ks
            case 8:
                m.reflection = ks;
                if (model == 8)
                    warnAt(illumLine,
                           "illum 8 (reflection without ray tracing) is approximated "
                           "by illum 3 (ray-traced reflection)");
                break;
            case 5:  // + Fresnel reflection
                m.reflection = ks;
                m.fresnel = FresnelMode::schlick;
                break;
            case 4:  // glass: transparency without bending, ray-traced reflection
            case 9:
            case 6:  // refraction
            case 7:  // refraction with Fresnel
                m.reflection = ks;
                m.transmission = Rgb(transparent ? 1.0 - d : 0.0);
                m.transmissionColor = tf;
                if (model == 4 || model == 9) m.ior = 1.0;
                if (model == 7) m.fresnel = FresnelMode::schlick;
                if (model == 9)
                    warnAt(illumLine,
                           "illum 9 (glass without ray-traced reflection) is "
                           "approximated by illum 4 (glass, ray-traced reflection)");
                if (!transparent)
                    warnAt(illumLine, fmt::format("illum {} asks for transparency but d is 1 (or "
                                                  "Tr 0): the material is opaque",
                                                  model));
                break;
            case 10:
                warnAt(illumLine,
                       "illum 10 (shadows on invisible surfaces) is not supported; "
                       "shaded as illum 2");
                break;
            default:
                warnAt(illumLine, fmt::format("illum {} is not a valid illumination model (0-10); "
                                              "shaded as illum 2",
                                              model));
                break;
        }
        // Dissolve outside glass: d·local + (1 − d)·what lies behind.
        if (transparent && model != 4 && model != 6 && model != 7 && model != 9) m.opacity = d;

        const auto loadMap = [&](const char* key, const std::string& file,
                                 const tinyobj::texture_option_t& option, TextureMap& map,
                                 std::string& path) {
            if (file.empty()) return;
            const int line = lineOfKey(key);
            path = resolveFilePath(folder, file);
            try {
                map.texture = loadTexture(path);
            } catch (const Error& e) {
                warnAt(line,
                       fmt::format("{} '{}' cannot be read ({}); ignored", key, path, e.message()));
                path.clear();
                return;
            }
            map.scale[0] = static_cast<float>(option.scale[0]);
            map.scale[1] = static_cast<float>(option.scale[1]);
            map.offset[0] = static_cast<float>(option.origin_offset[0]);
            map.offset[1] = static_cast<float>(option.origin_offset[1]);
            map.clamp = option.clamp;
        };
        loadMap("map_Ka", t.ambient_texname, t.ambient_texopt, out.maps.ambient, out.mapPaths[0]);
        loadMap("map_Kd", t.diffuse_texname, t.diffuse_texopt, out.maps.diffuse, out.mapPaths[1]);
        loadMap("map_Ks", t.specular_texname, t.specular_texopt, out.maps.specular,
                out.mapPaths[2]);
        loadMap("map_d", t.alpha_texname, t.alpha_texopt, out.maps.opacity, out.mapPaths[3]);
        if (model == 0) {  // the colour is Kd·map_Kd
            out.maps.emission = out.maps.diffuse;
            out.mapPaths[4] = out.mapPaths[1];
        }
        materials.push_back(std::move(out));
    }
    (void)warn;  // tinyobjloader's own warnings duplicate ours, without lines
    std::stable_sort(
        warnings.begin() + static_cast<std::ptrdiff_t>(firstWarning), warnings.end(),
        [](const Warning& a, const Warning& b) { return a.where.line < b.where.line; });
}

namespace {

// `release`: the text is a file mapping whose parsed pages may be dropped (they are read
// back from the file if an error needs them).
ObjModel parseObj(const char* data, std::size_t size, const std::string& name,
                  const std::string& folder, bool release) {
    ObjModel model;

    // Chunks of whole lines, about 1 MiB each.
    constexpr std::size_t kChunk = std::size_t{1} << 20;
    std::vector<Chunk> chunks;
    for (std::size_t at = 0; at < size;) {
        std::size_t stop = std::min(size, at + kChunk);
        while (stop < size && data[stop - 1] != '\n') ++stop;
        Chunk c;
        c.begin = data + at;
        c.end = data + stop;
        chunks.push_back(std::move(c));
        at = stop;
    }
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
        parseChunk(chunks[i]);
        if (release) {
            // Parsed text need not stay resident (the file is 3× the mesh it holds): the
            // whole pages inside the chunk go back to the page cache.
            const auto begin = reinterpret_cast<std::uintptr_t>(chunks[i].begin);
            const auto end = reinterpret_cast<std::uintptr_t>(chunks[i].end);
            const std::uintptr_t skip = (page - begin % page) % page;
            if (end > begin + skip) {
                const std::uintptr_t length = (end - begin - skip) / page * page;
                char* first = const_cast<char*>(chunks[i].begin) + skip;
                if (length > 0) ::madvise(first, length, MADV_DONTNEED);
            }
        }
    });
    const Positions where(name, chunks);
    for (const Chunk& c : chunks) {
        if (c.error) throw Error(where.at(c.error->at), c.error->message);
    }

    // Counts before each chunk, for the arrays and for relative indices.
    const std::size_t n = chunks.size();
    std::vector<std::size_t> vBefore(n + 1, 0), vtBefore(n + 1, 0), vnBefore(n + 1, 0),
        cornerBefore(n + 1, 0), faceBefore(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        vBefore[i + 1] = vBefore[i] + chunks[i].v.size() / 3;
        vtBefore[i + 1] = vtBefore[i] + chunks[i].vt.size() / 2;
        vnBefore[i + 1] = vnBefore[i] + chunks[i].vn.size() / 3;
        cornerBefore[i + 1] = cornerBefore[i] + chunks[i].corners.size() / 3;
        faceBefore[i + 1] = faceBefore[i] + chunks[i].faceSize.size();
    }
    const std::size_t vCount = vBefore[n], vtCount = vtBefore[n], vnCount = vnBefore[n];

    // Resolve and range-check every corner; note which corners carry vt and vn.
    std::vector<std::optional<ParseError>> rangeError(n);
    std::vector<std::uint8_t> allHaveVt(n, 1), allHaveVn(n, 1), anyVt(n, 0), anyVn(n, 0),
        direct(n, 1);
    const std::size_t count[3] = {vCount, vtCount, vnCount};
    static constexpr const char* kWhat[3] = {"vertex", "texture coordinate", "normal"};
    static constexpr const char* kPlural[3] = {"vertices", "texture coordinates", "normals"};
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        Chunk& c = chunks[i];
        const std::size_t before[3] = {vBefore[i], vtBefore[i], vnBefore[i]};
        // A face's corner from a position in `corners`, for the error's column.
        const auto cornerPosition = [&](std::size_t slotIndex) {
            const std::size_t corner = slotIndex / 3;
            std::size_t first = 0, f = 0;
            while (f < c.faceSize.size() && first + c.faceSize[f] <= corner)
                first += c.faceSize[f++];
            return cornerAt(c.begin + c.faceAt[f], c.end, corner - first);
        };
        bool relativeBad = false;
        for (const auto& [slotIndex, local] : c.relative) {
            const std::int64_t absolute = static_cast<std::int64_t>(before[slotIndex % 3]) + local;
            if (absolute < 0) {
                if (!rangeError[i])
                    rangeError[i] =
                        ParseError{cornerPosition(slotIndex),
                                   fmt::format("relative {} index points before the first {}",
                                               kWhat[slotIndex % 3], kWhat[slotIndex % 3])};
                relativeBad = true;
                continue;
            }
            c.corners[slotIndex] = static_cast<Index>(std::min<std::int64_t>(absolute, kMaxIndex));
        }
        if (relativeBad) return;
        for (std::size_t at = 0; at < c.corners.size(); at += 3) {
            const Index* idx = &c.corners[at];
            for (std::size_t a = 0; a < 3; ++a) {
                if (idx[a] == kMissing) continue;
                if (static_cast<std::size_t>(idx[a]) >= count[a] && !rangeError[i])
                    rangeError[i] =
                        ParseError{cornerPosition(at + a),
                                   fmt::format("{} index {} out of range (the file has {} {})",
                                               kWhat[a], static_cast<std::int64_t>(idx[a]) + 1,
                                               count[a], count[a] == 1 ? kWhat[a] : kPlural[a])};
            }
            if (idx[1] == kMissing)
                allHaveVt[i] = 0;
            else
                anyVt[i] = 1;
            if (idx[2] == kMissing)
                allHaveVn[i] = 0;
            else
                anyVn[i] = 1;
            if ((idx[1] != kMissing && idx[1] != idx[0]) ||
                (idx[2] != kMissing && idx[2] != idx[0]))
                direct[i] = 0;
        }
    });
    for (const auto& e : rangeError)
        if (e) throw Error(where.at(e->at), e->message);

    const auto all = [&](const std::vector<std::uint8_t>& f) {
        return std::all_of(f.begin(), f.end(), [](std::uint8_t x) { return x != 0; });
    };
    const auto some = [&](const std::vector<std::uint8_t>& f) {
        return std::any_of(f.begin(), f.end(), [](std::uint8_t x) { return x != 0; });
    };
    bool useVn = some(anyVn), useVt = some(anyVt);
    if (useVn && !all(allHaveVn)) {
        model.warnings.push_back({SourceLocation{name, 0, 0},
                                  "some faces have normals and some do not: all normals are "
                                  "computed instead"});
        useVn = false;
    }
    if (useVt && !all(allHaveVt))
        model.warnings.push_back({SourceLocation{name, 0, 0},
                                  "some faces have texture coordinates and some do not: the "
                                  "others get (0, 0)"});

    // Gather the flat arrays.
    const auto gather = [&](auto member, std::size_t total, std::size_t width) {
        std::vector<float> out(total * width);
        tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
            const std::vector<float>& src = chunks[i].*member;
            std::copy(
                src.begin(), src.end(),
                out.begin() + static_cast<std::ptrdiff_t>((member == &Chunk::v    ? vBefore[i]
                                                           : member == &Chunk::vt ? vtBefore[i]
                                                                                  : vnBefore[i]) *
                                                          width));
        });
        return out;
    };
    std::vector<float> positions = gather(&Chunk::v, vCount, 3);
    std::vector<float> texcoords = useVt ? gather(&Chunk::vt, vtCount, 2) : std::vector<float>();
    std::vector<float> normals = useVn ? gather(&Chunk::vn, vnCount, 3) : std::vector<float>();

    TriangleMesh& mesh = model.mesh;
    // Triangles per chunk (fans of the polygons), for the output offsets.
    std::vector<std::size_t> triBefore(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t t = 0;
        for (std::uint32_t s : chunks[i].faceSize) t += s - 2;
        triBefore[i + 1] = triBefore[i] + t;
    }
    const std::size_t triangles = triBefore[n];
    mesh.indices.resize(3 * triangles);

    // Material groups: usemtl names in first-use order.
    std::vector<std::uint32_t> faceGroupOfFace;
    bool grouped = false;
    for (const Chunk& c : chunks) grouped = grouped || !c.usemtl.empty();
    if (grouped) {
        mesh.groups.clear();
        mesh.groupLines.clear();
        std::map<std::string, std::uint32_t> groupIndex;
        const auto groupOf = [&](const std::string& g, const char* at) {
            const auto [it, added] =
                groupIndex.try_emplace(g, static_cast<std::uint32_t>(mesh.groups.size()));
            if (added) {
                mesh.groups.push_back(g);
                mesh.groupLines.push_back(at ? where.at(at, false).line : 0);
            }
            return it->second;
        };
        std::uint32_t current = std::numeric_limits<std::uint32_t>::max();
        faceGroupOfFace.resize(faceBefore[n]);
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t next = 0;
            for (std::size_t f = 0; f < chunks[i].faceSize.size(); ++f) {
                while (next < chunks[i].usemtl.size() && chunks[i].usemtl[next].first <= f) {
                    current = groupOf(chunks[i].usemtl[next].second, chunks[i].usemtlAt[next]);
                    ++next;
                }
                if (current == std::numeric_limits<std::uint32_t>::max())
                    current = groupOf("", nullptr);
                faceGroupOfFace[faceBefore[i] + f] = current;
            }
        }
        mesh.faceGroup.resize(triangles);
    }

    const bool directIndices =
        all(direct) && (!useVt || vtCount >= vCount) && (!useVn || vnCount >= vCount);
    if (directIndices) {
        // v, vt and vn agree everywhere (the common export): the OBJ's vertices as they are.
        tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
            const Chunk& c = chunks[i];
            std::size_t corner = 0, out = 3 * triBefore[i];
            for (std::size_t f = 0; f < c.faceSize.size(); ++f) {
                const std::size_t first = corner;
                for (std::uint32_t k = 2; k < c.faceSize[f]; ++k) {
                    if (grouped) mesh.faceGroup[out / 3] = faceGroupOfFace[faceBefore[i] + f];
                    for (const std::size_t at : {first, first + k - 1, first + k})
                        mesh.indices[out++] = static_cast<std::uint32_t>(c.corners[3 * at]);
                }
                corner += c.faceSize[f];
            }
        });
        mesh.positions = std::move(positions);
        if (useVn) {
            normals.resize(3 * vCount);
            mesh.normals = std::move(normals);
        }
        if (useVt) {
            texcoords.resize(2 * vCount);
            mesh.uvs = std::move(texcoords);
        }
    } else {
        // One vertex per distinct (v, vt, vn).
        struct KeyHash {
            std::size_t operator()(const std::array<Index, 3>& k) const {
                const auto h = [](Index x) {
                    return static_cast<std::size_t>(static_cast<std::uint32_t>(x));
                };
                return h(k[0]) * 73856093u ^ h(k[1]) * 19349663u ^ h(k[2]) * 83492791u;
            }
        };
        std::unordered_map<std::array<Index, 3>, std::uint32_t, KeyHash> vertexOf;
        vertexOf.reserve(vCount);
        std::size_t out = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Chunk& c = chunks[i];
            std::size_t corner = 0;
            for (std::size_t f = 0; f < c.faceSize.size(); ++f) {
                std::uint32_t ids[3] = {0, 0, 0};
                for (std::uint32_t k = 0; k < c.faceSize[f]; ++k) {
                    const Index* idx = &c.corners[3 * (corner + k)];
                    const std::array<Index, 3> key = {idx[0], useVt ? idx[1] : kMissing,
                                                      useVn ? idx[2] : kMissing};
                    const auto [it, added] = vertexOf.try_emplace(
                        key, static_cast<std::uint32_t>(mesh.positions.size() / 3));
                    if (added) {
                        const auto v = static_cast<std::size_t>(idx[0]);
                        mesh.positions.insert(mesh.positions.end(), &positions[3 * v],
                                              &positions[3 * v] + 3);
                        if (useVt) {
                            const bool has = key[1] != kMissing;
                            const auto t = has ? static_cast<std::size_t>(key[1]) : 0;
                            mesh.uvs.push_back(has ? texcoords[2 * t] : 0.0f);
                            mesh.uvs.push_back(has ? texcoords[2 * t + 1] : 0.0f);
                        }
                        if (useVn) {
                            const auto nn = static_cast<std::size_t>(key[2]);
                            mesh.normals.insert(mesh.normals.end(), &normals[3 * nn],
                                                &normals[3 * nn] + 3);
                        }
                    }
                    // Fan: (0, k − 1, k) for k ≥ 2.
                    if (k == 0) ids[0] = it->second;
                    if (k == 1) ids[1] = it->second;
                    if (k >= 2) {
                        ids[2] = it->second;
                        if (grouped) mesh.faceGroup[out / 3] = faceGroupOfFace[faceBefore[i] + f];
                        mesh.indices[out++] = ids[0];
                        mesh.indices[out++] = ids[1];
                        mesh.indices[out++] = ids[2];
                        ids[1] = ids[2];
                    }
                }
                corner += c.faceSize[f];
            }
        }
    }

    // Normals from the file: unit length; a zero one means the file's normals cannot be used.
    if (!mesh.normals.empty()) {
        std::size_t zero = 0;
        for (std::size_t v = 0; v < mesh.normals.size(); v += 3) {
            float* nn = &mesh.normals[v];
            const float length = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            if (!(length > 0.0f)) {
                ++zero;
                continue;
            }
            if (length != 1.0f)
                for (int k = 0; k < 3; ++k) nn[k] /= length;
        }
        if (zero > 0) {
            model.warnings.push_back(
                {SourceLocation{name, 0, 0},
                 fmt::format("{} zero-length normals: all normals are computed instead", zero)});
            mesh.normals.clear();
        }
    }
    removeDegenerate(mesh);
    if (mesh.skippedDegenerate > 0)
        model.warnings.push_back(
            {SourceLocation{name, 0, 0},
             fmt::format("{} degenerate triangles (zero area) skipped", mesh.skippedDegenerate)});
    if (mesh.triangleCount() == 0) throw Error(SourceLocation{name, 0, 0}, "the OBJ has no faces");

    // Keywords illum does not use, once each with their count.
    std::map<std::string, std::pair<const char*, std::size_t>> ignored;
    for (const Chunk& c : chunks)
        for (const auto& [key, first] : c.ignored) {
            auto [it, added] = ignored.try_emplace(key, first);
            if (!added) it->second.second += first.second;
        }
    for (const auto& [key, first] : ignored)
        model.warnings.push_back(
            {where.at(first.first, false),
             fmt::format("'{}' is not supported by illum; {} such line{} ignored", key,
                         first.second, first.second == 1 ? "" : "s")});

    // The material libraries.
    for (const Chunk& c : chunks) {
        for (const auto& [at, library] : c.mtllib) {
            const std::string path = resolveFilePath(folder, library);
            std::string mtl;
            try {
                mtl = readFileText(path);
            } catch (const Error&) {
                model.warnings.push_back(
                    {where.at(at, false),
                     fmt::format("cannot open the material library '{}'; its materials get the "
                                 "default material",
                                 path)});
                continue;
            }
            readMtlString(mtl, path, std::filesystem::path(path).parent_path().string(),
                          model.materials, model.warnings);
        }
    }
    return model;
}

}  // namespace

ObjModel readObjString(const std::string& text, const std::string& name,
                       const std::string& folder) {
    return parseObj(text.data(), text.size(), name, folder, false);
}

std::shared_ptr<const ObjModel> loadObjCached(const std::string& path) {
    return cached<ObjModel>(path,
                            [&] { return std::make_shared<const ObjModel>(readObjFile(path)); });
}

ObjModel readObjFile(const std::string& path) {
    const MappedFile file(path);
    const Memory m = file.memory();
    return parseObj(m.data ? m.data : "", m.size, path,
                    std::filesystem::path(path).parent_path().string(), true);
}

}  // namespace illum
