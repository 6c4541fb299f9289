// SPDX-License-Identifier: Apache-2.0
// ObjModel to bytes and back (model_transfer.h): little more than the vectors' bytes, in a
// fixed order, each behind its length; everything read back is checked before it is used.

#include "illum/io/model_transfer.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "illum/shading/validate.h"

namespace illum {

namespace {

constexpr std::uint32_t kModelTag = 0x4d4f444c;  // "MODL"
constexpr std::uint32_t kErrorTag = 0x45525252;  // "ERRR"
constexpr int kMapCount = 5;

static_assert(std::is_trivially_copyable_v<Material>);

class Writer {
  public:
    template <typename T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    void text(const std::string& s) {
        value(static_cast<std::uint64_t>(s.size()));
        out_ += s;
    }
    template <typename T>
    void array(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        value(static_cast<std::uint64_t>(v.size()));
        if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void location(const SourceLocation& l) {
        text(l.file);
        value(l.line);
        value(l.column);
    }
    std::string take() { return std::move(out_); }

  private:
    std::string out_;
};

class Reader {
  public:
    Reader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(SourceLocation{name_, 0, 0},
                    "cannot import the model: its reader sent " + what);
    }
    template <typename T>
    T value() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        need(sizeof(T));
        std::memcpy(&v, bytes_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string text() {
        const auto n = value<std::uint64_t>();
        need(n);
        std::string s(bytes_.substr(at_, n));
        at_ += n;
        return s;
    }
    template <typename T>
    std::vector<T> array() {
        const auto n = value<std::uint64_t>();
        if (n > (bytes_.size() - at_) / sizeof(T)) fail("a truncated model");
        std::vector<T> v(n);
        if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
        at_ += n * sizeof(T);
        return v;
    }
    SourceLocation location() {
        SourceLocation l;
        l.file = text();
        l.line = value<int>();
        l.column = value<int>();
        return l;
    }
    bool done() const { return at_ == bytes_.size(); }

  private:
    void need(std::uint64_t n) const {
        if (n > bytes_.size() - at_) fail("a truncated model");
    }
    std::string_view bytes_;
    const std::string& name_;
    std::size_t at_ = 0;
};

// The maps in MaterialMaps' order (ambient, diffuse, specular, opacity, emission).
std::array<const TextureMap*, kMapCount> mapsIn(const MaterialMaps& m) {
    return {&m.ambient, &m.diffuse, &m.specular, &m.opacity, &m.emission};
}
std::array<TextureMap*, kMapCount> mapsIn(MaterialMaps& m) {
    return {&m.ambient, &m.diffuse, &m.specular, &m.opacity, &m.emission};
}

// The mesh's arrays agree with each other: sizes, and every index within what it indexes.
void checkMesh(const TriangleMesh& m, const Reader& r) {
    const std::size_t vertices = m.positions.size() / 3;
    const auto within = [&](const std::vector<std::uint32_t>& v, std::size_t n, const char* what) {
        for (const std::uint32_t i : v)
            if (i >= n) r.fail(fmt::format("{} {} of {}", what, i, n));
    };
    if (m.positions.size() % 3 != 0) r.fail("positions not in threes");
    if (!m.normals.empty() && m.normals.size() != m.positions.size()) r.fail("a normal count");
    if (!m.uvs.empty() && m.uvs.size() != 2 * vertices) r.fail("a texture coordinate count");
    if (!m.colors.empty() && m.colors.size() != m.positions.size()) r.fail("a colour count");
    if (m.indices.size() % 3 != 0 || m.segments.size() % 2 != 0) r.fail("a primitive count");
    if (m.groups.empty() || m.groupLines.size() != m.groups.size()) r.fail("a group count");
    if (!m.faceGroup.empty() && m.faceGroup.size() != m.indices.size() / 3)
        r.fail("a triangle group count");
    if (!m.pointGroup.empty() && m.pointGroup.size() != m.points.size())
        r.fail("a point group count");
    if (!m.segmentGroup.empty() && m.segmentGroup.size() != m.segments.size() / 2)
        r.fail("a segment group count");
    within(m.indices, vertices, "vertex");
    within(m.points, vertices, "vertex");
    within(m.segments, vertices, "vertex");
    within(m.faceGroup, m.groups.size(), "group");
    within(m.pointGroup, m.groups.size(), "group");
    within(m.segmentGroup, m.groups.size(), "group");
    // As the readers bound them: finite coordinates within ±10¹⁵, finite attributes.
    for (const float p : m.positions)
        if (!(std::abs(p) <= 1e15f)) r.fail("a vertex beyond ±1e15");
    for (const std::vector<float>* v : {&m.normals, &m.uvs, &m.colors})
        for (const float x : *v)
            if (!std::isfinite(x)) r.fail("a value that is not finite");
}

void checkMaterial(const Material& m, const Reader& r) {
    const auto finite = [](const Rgb& c) {
        return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
    };
    for (const Rgb* c :
         {&m.ambient, &m.diffuse, &m.specular, &m.shininess, &m.diffuseColor, &m.specularColor,
          &m.reflection, &m.transmission, &m.transmissionColor, &m.emission})
        if (!finite(*c)) r.fail("a material value that is not finite");
    if (m.fresnel != FresnelMode::none && m.fresnel != FresnelMode::schlick)
        r.fail("an unknown Fresnel mode");
    if (m.specularWeight != SpecularWeight::constant && m.specularWeight != SpecularWeight::schlick)
        r.fail("an unknown specular weight");
    if (const auto bad = check(m)) r.fail("a material whose " + bad->message);
}

}  // namespace

std::string packModel(const ObjModel& model) {
    Writer w;
    w.value(kModelTag);
    const TriangleMesh& m = model.mesh;
    w.array(m.positions);
    w.array(m.normals);
    w.array(m.uvs);
    w.array(m.indices);
    w.array(m.faceGroup);
    w.value(static_cast<std::uint64_t>(m.groups.size()));
    for (const std::string& g : m.groups) w.text(g);
    w.array(m.groupLines);
    w.value(static_cast<std::uint64_t>(m.skippedDegenerate));
    w.array(m.colors);
    w.array(m.points);
    w.array(m.segments);
    w.array(m.pointGroup);
    w.array(m.segmentGroup);
    // Every texture once, by index: the file's own images, then the others the maps use.
    std::vector<const Texture*> textures;
    std::map<const Texture*, std::int64_t> indexOf;
    const auto add = [&](const Texture* t) -> std::int64_t {
        if (!t) return -1;
        auto [it, added] = indexOf.try_emplace(t, static_cast<std::int64_t>(textures.size()));
        if (added) textures.push_back(t);
        return it->second;
    };
    std::vector<std::int64_t> embedded;
    for (const auto& t : model.embeddedTextures) embedded.push_back(add(t.get()));
    for (const ObjMaterial& om : model.materials)
        for (const TextureMap* map : mapsIn(om.maps)) add(map->texture.get());
    w.value(static_cast<std::uint64_t>(textures.size()));
    for (const Texture* t : textures) {
        w.value(t->width);
        w.value(t->height);
        w.value(static_cast<std::uint8_t>(t->hasAlpha));
        w.text(t->path);
        w.array(t->texels);
    }
    w.array(embedded);
    w.value(static_cast<std::uint64_t>(model.materials.size()));
    for (const ObjMaterial& om : model.materials) {
        w.text(om.name);
        w.value(om.material);
        for (const TextureMap* map : mapsIn(om.maps)) {
            w.value(add(map->texture.get()));
            for (const float x : {map->scale[0], map->scale[1], map->offset[0], map->offset[1]})
                w.value(x);
            w.value(static_cast<std::uint8_t>(map->clamp));
        }
        for (const std::string& p : om.mapPaths) w.text(p);
        w.location(om.where);
    }
    w.value(static_cast<std::uint64_t>(model.warnings.size()));
    for (const Warning& warning : model.warnings) {
        w.location(warning.where);
        w.text(warning.message);
    }
    return w.take();
}

std::string packError(const Error& error) {
    Writer w;
    w.value(kErrorTag);
    w.location(error.location());
    w.text(error.message());
    return w.take();
}

ObjModel unpackModel(std::string_view bytes, const std::string& name) {
    Reader r(bytes, name);
    const auto tag = r.value<std::uint32_t>();
    if (tag == kErrorTag) {
        SourceLocation where = r.location();
        const std::string message = r.text();
        throw Error(std::move(where), message);
    }
    if (tag != kModelTag) r.fail("no model");
    ObjModel model;
    TriangleMesh& m = model.mesh;
    m.positions = r.array<float>();
    m.normals = r.array<float>();
    m.uvs = r.array<float>();
    m.indices = r.array<std::uint32_t>();
    m.faceGroup = r.array<std::uint32_t>();
    const auto groups = r.value<std::uint64_t>();
    if (groups > bytes.size()) r.fail("a group count");
    m.groups.clear();
    for (std::uint64_t i = 0; i < groups; ++i) m.groups.push_back(r.text());
    m.groupLines = r.array<int>();
    m.skippedDegenerate = static_cast<std::size_t>(r.value<std::uint64_t>());
    m.colors = r.array<float>();
    m.points = r.array<std::uint32_t>();
    m.segments = r.array<std::uint32_t>();
    m.pointGroup = r.array<std::uint32_t>();
    m.segmentGroup = r.array<std::uint32_t>();
    checkMesh(m, r);
    if (!m.drawsAnything()) r.fail("a model with nothing to draw");

    const auto textureCount = r.value<std::uint64_t>();
    if (textureCount > bytes.size()) r.fail("a texture count");
    std::vector<std::shared_ptr<const Texture>> textures;
    for (std::uint64_t i = 0; i < textureCount; ++i) {
        auto t = std::make_shared<Texture>();
        t->width = r.value<int>();
        t->height = r.value<int>();
        t->hasAlpha = r.value<std::uint8_t>() != 0;
        t->path = r.text();
        t->texels = r.array<std::uint8_t>();
        if (t->width < 1 || t->height < 1 || t->width > 65536 || t->height > 65536 ||
            t->texels.size() != 4 * static_cast<std::size_t>(t->width) * t->height)
            r.fail("a texture of the wrong size");
        textures.push_back(std::move(t));
    }
    const auto textureAt = [&](std::int64_t i) -> std::shared_ptr<const Texture> {
        if (i == -1) return nullptr;
        if (i < 0 || static_cast<std::uint64_t>(i) >= textures.size()) r.fail("a texture index");
        return textures[static_cast<std::size_t>(i)];
    };
    for (const std::int64_t i : r.array<std::int64_t>())
        model.embeddedTextures.push_back(textureAt(i));
    const auto materials = r.value<std::uint64_t>();
    if (materials > bytes.size()) r.fail("a material count");
    for (std::uint64_t i = 0; i < materials; ++i) {
        ObjMaterial om;
        om.name = r.text();
        om.material = r.value<Material>();
        checkMaterial(om.material, r);
        for (TextureMap* map : mapsIn(om.maps)) {
            map->texture = textureAt(r.value<std::int64_t>());
            for (float* x : {&map->scale[0], &map->scale[1], &map->offset[0], &map->offset[1]}) {
                *x = r.value<float>();
                if (!std::isfinite(*x)) r.fail("a texture transform that is not finite");
            }
            map->clamp = r.value<std::uint8_t>() != 0;
        }
        for (std::string& p : om.mapPaths) p = r.text();
        om.where = r.location();
        model.materials.push_back(std::move(om));
    }
    const auto warnings = r.value<std::uint64_t>();
    if (warnings > bytes.size()) r.fail("a warning count");
    for (std::uint64_t i = 0; i < warnings; ++i) {
        Warning warning;
        warning.where = r.location();
        warning.message = r.text();
        model.warnings.push_back(std::move(warning));
    }
    if (!r.done()) r.fail("more than a model");
    return model;
}

}  // namespace illum
