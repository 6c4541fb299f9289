// SPDX-License-Identifier: Apache-2.0
#include "illum/render/renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <emmintrin.h>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "illum/image/srgb.h"
#include "illum/render/coverage.h"
#include "illum/render/integrator.h"
#include "illum/render/srgb_codes.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/util/error.h"

namespace illum {

namespace {

constexpr int kTile = 16;  // pixels per tile side
constexpr int kBlock = 4;  // a packet covers kBlock × kBlock pixels
constexpr int kLanes = kBlock * kBlock;
// aovChannel's answer for the samples AOV, which is no channel of the packets.
constexpr int kSamplesChannel = -2;
// Adaptive sampling with tiles handed out: the blocks of a tile and one around it, a side.
constexpr int kOwnBlocks = kTile / kBlock + 2;

// Lanes r, g and b of a block's row as its 4 pixels' RGB, at `to` (any alignment).
void storeRgb4(float* to, __m128 r, __m128 g, __m128 b) {
    const __m128 rgLo = _mm_unpacklo_ps(r, g);                                   // r0 g0 r1 g1
    const __m128 rgHi = _mm_unpackhi_ps(r, g);                                   // r2 g2 r3 g3
    const __m128 gbLo = _mm_unpacklo_ps(g, b);                                   // g0 b0 g1 b1
    const __m128 gbHi = _mm_unpackhi_ps(g, b);                                   // g2 b2 g3 b3
    const __m128 b0r1 = _mm_shuffle_ps(b, r, _MM_SHUFFLE(1, 1, 0, 0));           // b0 b0 r1 r1
    const __m128 b2r3 = _mm_shuffle_ps(gbHi, rgHi, _MM_SHUFFLE(2, 2, 1, 1));     // b2 b2 r3 r3
    _mm_storeu_ps(to, _mm_shuffle_ps(rgLo, b0r1, _MM_SHUFFLE(2, 0, 1, 0)));      // r0 g0 b0 r1
    _mm_storeu_ps(to + 4, _mm_shuffle_ps(gbLo, rgHi, _MM_SHUFFLE(1, 0, 3, 2)));  // g1 b1 r2 g2
    _mm_storeu_ps(to + 8, _mm_shuffle_ps(b2r3, gbHi, _MM_SHUFFLE(3, 2, 2, 0)));  // b2 r3 g3 b3
}

}  // namespace

namespace {

// The first of PacketOutput's channels holding `aov`, and whether it is a scalar; −1 for the
// AOVs that are always zero so far, kSamplesChannel for the samples count.
int aovChannel(Aov aov, bool& scalar) {
    scalar = false;
    switch (aov) {
        case Aov::ambient:
            return PacketOutput::kAmbient;
        case Aov::diffuse:
            return PacketOutput::kDiffuse;
        case Aov::specular:
            return PacketOutput::kSpecular;
        case Aov::normal:
            return PacketOutput::kNormal;
        case Aov::depth:
            scalar = true;
            return PacketOutput::kDepth;
        case Aov::s0:
            scalar = true;
            return PacketOutput::kS0;
        case Aov::nDotL:
            scalar = true;
            return PacketOutput::kNDotL;
        case Aov::reflected:
            return PacketOutput::kReflected;
        case Aov::transmitted:
            return PacketOutput::kTransmitted;
        case Aov::samples:
            scalar = true;
            return kSamplesChannel;
    }
    return -1;
}

// What a pixel's first sample hit, for adaptive refinement: 0 for nothing, else one number
// per (object, material) pair ((object + 1)·materials + material, exact below 2³² pairs).
std::uint32_t hitIdentity(const detail::SceneData& data, const RTCRayHit16& packet, int lane) {
    const unsigned geom = packet.hit.geomID[lane];
    if (geom == RTC_INVALID_GEOMETRY_ID) return 0;
    const unsigned prim = packet.hit.primID[lane];
    const detail::GeometrySlot& slot = data.geometry->slot(packet.hit.instID[0][lane], geom);
    int object = 0;
    int material = 0;
    switch (slot.kind) {
        case detail::GeometryKind::spheres:
            object = slot.spheres->object[prim];
            material = slot.spheres->material[prim];
            break;
        case detail::GeometryKind::planes:
            object = slot.planes->object[prim];
            material = slot.planes->material[prim];
            break;
        case detail::GeometryKind::triangles:
            object = slot.triangles->object[prim];
            material = slot.triangles->material[prim];
            break;
        case detail::GeometryKind::mesh: {
            const detail::MeshSet& m = data.geometry->meshes[static_cast<std::size_t>(slot.mesh)];
            object = m.object;
            material = m.materialOf(prim);
            break;
        }
        case detail::GeometryKind::points:
            object = slot.points->object[prim];
            material = slot.points->material[prim];
            break;
        case detail::GeometryKind::lines:
            object = slot.lines->object[prim];
            material = slot.lines->material[prim];
            break;
    }
    const auto materials = static_cast<std::uint32_t>(data.description.materials.size());
    return (static_cast<std::uint32_t>(object) + 1u) * std::max(materials, 1u) +
           static_cast<std::uint32_t>(material);
}

// Adaptive sampling's first pass over a region of the image, in byte planes: each pixel's
// colour in 8-bit sRGB codes (planes 0-2), then the low bytes of what it hit (hitIdentity,
// as many as the scene needs: planesFor). A plane holds the region's blocks row after row,
// `blocksX` a row from block (bx0, by0) (in blocks), each block's 16 bytes its lanes (its
// pixels row-major): a block's plane is one 16-byte store. Plane c's byte of the pixel (x, y)
// is plane[c][at(x, y)]. Each block also has a summary (summarise), at summary[block(x, y)].
// The region is the whole image's blocks, or a tile's and one block around it.
constexpr int kColorPlanes = 3;
constexpr int kPlanes = kColorPlanes + 4;  // at most (planesFor)
constexpr int kSummaryPlanes = 8;          // a summary's: kPlanes and one left 0

struct FirstPassView {
    std::uint8_t* plane[kPlanes] = {};
    __m128i* summary = nullptr;
    int bx0 = 0, by0 = 0, blocksX = 0;
    std::size_t blockStride = kLanes;  // from a block's bytes of a plane to the next block's
    /// The index of the block holding pixel (x, y).
    std::size_t block(int x, int y) const {
        return static_cast<std::size_t>(y / kBlock - by0) * static_cast<std::size_t>(blocksX) +
               static_cast<std::size_t>(x / kBlock - bx0);
    }
    std::size_t at(int x, int y) const {
        return block(x, y) * blockStride +
               static_cast<std::size_t>((y % kBlock) * kBlock + x % kBlock);
    }
};

// The largest byte of each of 8 vectors of 16 bytes, as bytes 0-7 (and again 8-15): a tree of
// byte maxima, two vectors' halves side by side at each level.
__m128i largestBytes8(const __m128i (&v)[kSummaryPlanes]) {
    __m128i half[4];  // bytes 0-7: v[2i]'s 8 maxima of pairs, 8-15: v[2i + 1]'s
    for (std::size_t i = 0; i < 4; ++i)
        half[i] = _mm_max_epu8(_mm_unpacklo_epi64(v[2 * i], v[2 * i + 1]),
                               _mm_unpackhi_epi64(v[2 * i], v[2 * i + 1]));
    __m128i quarter[2];  // dword j: v[4i + j]'s 4 maxima of quarters
    for (std::size_t i = 0; i < 2; ++i) {
        const __m128 a = _mm_castsi128_ps(half[2 * i]);
        const __m128 b = _mm_castsi128_ps(half[2 * i + 1]);
        quarter[i] = _mm_max_epu8(_mm_castps_si128(_mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0))),
                                  _mm_castps_si128(_mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1))));
        quarter[i] = _mm_max_epu8(quarter[i], _mm_srli_epi32(quarter[i], 16));
        quarter[i] = _mm_and_si128(_mm_max_epu8(quarter[i], _mm_srli_epi32(quarter[i], 8)),
                                   _mm_set1_epi32(0xff));
    }
    const __m128i words = _mm_packs_epi32(quarter[0], quarter[1]);  // 8 values below 256
    return _mm_packus_epi16(words, words);
}

// A block's summary, from its planes (those a scene does not use 0): bytes 0-7 each plane's
// largest value over the block's lanes, bytes 8-15 the largest of its complement (255 − the
// smallest value). The summary of several blocks is their summaries' bytewise maximum.
__m128i summarise(const __m128i (&planes)[kSummaryPlanes]) {
    const __m128i ones = _mm_set1_epi8(-1);
    __m128i complement[kSummaryPlanes];
    for (int c = 0; c < kSummaryPlanes; ++c) complement[c] = _mm_xor_si128(planes[c], ones);
    return _mm_unpacklo_epi64(largestBytes8(planes), largestBytes8(complement));
}

// Whether no two pixels of the blocks a summary covers differ as adaptive sampling compares
// neighbours: in each plane the largest value less the smallest at most limit's 16-bit lane
// (the threshold for the colour planes, 0 for the others).
bool flat(__m128i summary, __m128i limit) {
    const __m128i zero = _mm_setzero_si128();
    const __m128i spread = _mm_sub_epi16(
        _mm_add_epi16(_mm_unpacklo_epi8(summary, zero), _mm_unpackhi_epi8(summary, zero)),
        _mm_set1_epi16(255));
    return _mm_movemask_epi8(_mm_cmpgt_epi16(spread, limit)) == 0;
}

// The planes a scene's first pass uses: the colour's and the low bytes of hitIdentity that its
// largest identity needs ((objects + 1)·materials − 1): one byte for up to 255 pairs.
int planesFor(const detail::SceneData& data) {
    const std::uint64_t materials = std::max<std::uint64_t>(data.description.materials.size(), 1);
    const std::uint64_t largest = (data.description.objects.size() + 1) * materials;
    int bytes = 1;
    while (bytes < 4 && (largest >> (8 * bytes)) != 0) ++bytes;
    return kColorPlanes + bytes;
}

// 8-bit sRGB codes for adaptive sampling's comparison, from a table of 4096 steps of the
// linear value: within one code of toByte's (the steps are 0.8 codes at the steepest, near
// black), and no search.
class SrgbCodes {
  public:
    SrgbCodes() {
        for (int i = 0; i <= kSteps; ++i)
            table_[static_cast<std::size_t>(i)] =
                toByte(static_cast<float>((i + 0.5) / kSteps), Encoding::srgb);
    }
    std::uint8_t of(float linear) const {
        // NaN and negatives → 0, as toByte; 1 and above → the last entry (255).
        const float scaled = linear * static_cast<float>(kSteps);
        const int i = scaled > 0.0f ? static_cast<int>(std::min(scaled, float{kSteps})) : 0;
        return table_[static_cast<std::size_t>(i)];
    }
    /// of() for the 16 values of each of `rows` rows (linear[r][0..15] into out[r]): in the
    /// baseline their table indices 4 at a time (maxps gives 0 for NaN, as of()), then the
    /// bytes one by one; in the wider instruction sets gathered.
    void ofLanes(Isa isa, const float (*linear)[kLanes], int rows,
                 std::uint8_t (*out)[kLanes]) const {
        if (isa == Isa::avx512)
            return detail::srgbCodesAvx512(linear[0], rows, table_.data(), float{kSteps}, out[0]);
        if (isa == Isa::avx2)
            return detail::srgbCodesAvx2(linear[0], rows, table_.data(), float{kSteps}, out[0]);
        const __m128 steps = _mm_set1_ps(static_cast<float>(kSteps));  // the scale and the last
        for (int row = 0; row < rows; ++row) {
            alignas(16) std::int32_t index[kLanes];
            for (int q = 0; q < kLanes; q += 4) {
                const __m128 scaled = _mm_mul_ps(_mm_loadu_ps(linear[row] + q), steps);
                _mm_store_si128(
                    reinterpret_cast<__m128i*>(index + q),
                    _mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(scaled, _mm_setzero_ps()), steps)));
            }
            for (int i = 0; i < kLanes; ++i)
                out[row][i] = table_[static_cast<std::size_t>(index[i])];
        }
    }

  private:
    static constexpr int kSteps = 4096;
    // kSteps + 1 codes, and 3 bytes that the gathers read past the last (4 bytes a lane).
    std::array<std::uint8_t, kSteps + 4> table_{};
};

// A row of a tile, 16 bytes: one SSE2 register.
static_assert(kTile == 16);
using TileRow = std::uint8_t __attribute__((vector_size(16)));

__m128i loadRow(const std::uint8_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}

// The whole image's first pass, kept from one render to the next (a viewer or a benchmark
// renders frame after frame): fresh pages for a large image cost as much as the comparisons.
// One buffer of at most kKeptWords is kept; concurrent renders take their own.
class FirstPassMemory {
  public:
    /// For an image of `blocks` blocks: `planes` planes and the summaries.
    FirstPassMemory(std::size_t blocks, int planes)
        : blocks_(blocks),
          planes_(planes),
          words_((static_cast<std::size_t>(planes) + 1) * blocks * (kLanes / 4)) {
        {
            Kept& k = kept();
            const std::lock_guard lock(k.mutex);
            if (k.words >= words_) {
                buffer_ = std::move(k.buffer);
                words_ = k.words;
                k.words = 0;
            }
        }
        // Not zeroed: the first pass writes every pixel before the second reads it. On huge
        // pages as images are: in a fresh process a 1080p image's planes (then 15 MB) faulted
        // in 4 KiB at a time cost the first pass more than its rays (bench/README.md,
        // "Adaptive anti-aliasing").
        if (!buffer_) buffer_.reset(static_cast<std::uint32_t*>(allocateImageMemory(words_ * 4)));
    }
    ~FirstPassMemory() {
        if (words_ > kKeptWords) return;
        Kept& k = kept();
        const std::lock_guard lock(k.mutex);
        if (words_ > k.words) {
            k.buffer = std::move(buffer_);
            k.words = words_;
        }
    }
    FirstPassMemory(const FirstPassMemory&) = delete;
    FirstPassMemory& operator=(const FirstPassMemory&) = delete;

    /// A view of the whole image, `blocksX` blocks a row: a block's planes side by side (a
    /// block's bytes, a cache line for 4 planes, written at once), then the summaries.
    FirstPassView view(int blocksX) const {
        FirstPassView v;
        auto* bytes = reinterpret_cast<std::uint8_t*>(buffer_.get());
        for (int c = 0; c < planes_; ++c) v.plane[c] = bytes + static_cast<std::size_t>(c) * kLanes;
        v.blockStride = static_cast<std::size_t>(planes_) * kLanes;
        v.summary = reinterpret_cast<__m128i*>(bytes + v.blockStride * blocks_);
        v.blocksX = blocksX;
        return v;
    }

  private:
    static constexpr std::size_t kKeptWords = std::size_t{1} << 25;  // 128 MiB: 4K images
    struct Free {
        void operator()(std::uint32_t* p) const { std::free(p); }
    };
    using Buffer = std::unique_ptr<std::uint32_t[], Free>;
    struct Kept {
        std::mutex mutex;
        Buffer buffer;
        std::size_t words = 0;
    };
    static Kept& kept() {
        static Kept k;
        return k;
    }
    std::size_t blocks_;
    int planes_;
    std::size_t words_;
    Buffer buffer_;
};

// The valid lanes of a packet whose first n lanes are set: kLanes ints from
// kFirstLanesValid + kLanes − n.
constexpr int kFirstLanesValid[2 * kLanes] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                              -1, -1, -1, -1, -1, 0,  0,  0,  0,  0,  0,
                                              0,  0,  0,  0,  0,  0,  0,  0,  0,  0};

// Two-stage refinement: a thread's buffer for the values of a tile's traced strata, as the
// packets left them (a channel's 16 lanes after another packet's), `channels` × kStrataStride
// floats, grown once per thread to the largest asked for: 8 strata of every pixel at most,
// then 16 lanes of zeros (kZeroSlot), never written, that the strata not traced take.
constexpr int kStrataSlots = 8 * kTile * kTile;
constexpr int kZeroSlot = kStrataSlots;
constexpr std::size_t kStrataStride = kStrataSlots + 16;
float* stagedValues(int channels) {
    thread_local std::vector<float> values;
    const std::size_t size = static_cast<std::size_t>(channels) * kStrataStride;
    if (values.size() < size) values.resize(size);
    return values.data();
}

}  // namespace

int renderTileCount(int width, int height) {
    return ((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile);
}

RenderTile renderTileRect(int width, int height, int tile) {
    const int tilesX = (width + kTile - 1) / kTile;
    RenderTile r;
    r.x0 = (tile % tilesX) * kTile;
    r.y0 = (tile / tilesX) * kTile;
    r.x1 = std::min(r.x0 + kTile, width);
    r.y1 = std::min(r.y0 + kTile, height);
    return r;
}

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Image image;
    renderInto(scene, image, options, stats);
    return image;
}

void renderInto(const Scene& scene, Image& image, const RenderOptions& options, RenderStats* stats,
                std::vector<Image>* aovImages) {
    const auto start = std::chrono::steady_clock::now();
    const detail::SceneData& data = scene.data();
    const SceneDescription& desc = data.description;
    const int width = options.width.value_or(desc.output.width);
    const int height = options.height.value_or(desc.output.height);
    const int samples = options.samples.value_or(desc.output.samples);
    const bool adaptive = options.adaptive.value_or(desc.output.adaptive);
    const int threshold = options.adaptiveThreshold.value_or(desc.output.adaptiveThreshold);
    const int k = static_cast<int>(std::lround(std::sqrt(std::max(samples, 1))));
    if (width < 1 || height < 1 || width > 65536 || height > 65536 || k * k != samples)
        throw Error(
            fmt::format("cannot render {}x{} pixels at {} samples per pixel (sizes 1 to "
                        "65536, samples a square k*k)",
                        width, height, samples));
    if (threshold < 0 || threshold > 255)
        throw Error(fmt::format("adaptive_threshold must be in [0, 255] (got {})", threshold));
    const Camera camera(desc.camera, width, height);
    const ShadingContext context(data, camera);

    if (image.width != width || image.height != height) image = Image(width, height);
    const bool aovs = !options.aovs.empty() && aovImages;
    if (aovImages) {
        const bool reuse = aovImages->size() == options.aovs.size() &&
                           std::all_of(aovImages->begin(), aovImages->end(), [&](const Image& a) {
                               return a.width == width && a.height == height;
                           });
        if (!reuse) aovImages->assign(options.aovs.size(), Image(width, height));
    }
    const int channels = aovs ? PacketOutput::kCount : 3;
    const bool depthCue = desc.depthCue.has_value();
    const int tileCount = renderTileCount(width, height);
    // Adaptive sampling takes two passes over the tiles: the first sample, then refinement.
    const int passes = adaptive ? 2 : 1;
    // A cache line each: tiles write the counters while every block reads `cancelled`.
    alignas(64) std::atomic<int> tilesDone{0};
    alignas(64) std::atomic<bool> cancelled{false};
    alignas(64) std::atomic<std::uint64_t> shadowRaysTraced{0};
    alignas(64) std::atomic<std::uint64_t> refinedPixels{0};
    alignas(64) std::atomic<std::uint64_t> refinedRays{0};
    std::mutex progressMutex;
    // Refined pixels take the k×k strata of uniform sampling (samples: 1 takes 3×3); with an
    // odd k the centre stratum's sample is the first pass's, which is kept.
    const int refineCount = adaptive ? adaptiveRefinedSamples(samples) : samples;
    const int refineSide = static_cast<int>(std::lround(std::sqrt(refineCount)));
    const bool keepCentre = refineSide % 2 == 1;
    const int centre = refineCount / 2;
    // Refined pixels of 3×3 strata (samples: 1) take them in two stages: the four corner
    // strata first (five samples with the centre), the other four only where those five
    // differ (docs/cli.md, "Adaptive anti-aliasing").
    const bool staged = adaptive && adaptiveStaged(samples);
    static constexpr int kCorners[4] = {0, 2, 6, 8};
    static constexpr int kEdges[4] = {1, 3, 5, 7};
    // The centre of a refined pixel's sample s, stratum (s % refineSide, s / refineSide), from
    // the pixel's corner: across and down.
    std::vector<double> stratumX(static_cast<std::size_t>(refineCount));
    std::vector<double> stratumY(static_cast<std::size_t>(refineCount));
    for (int s = 0; s < refineCount; ++s) {
        const int column = s % refineSide, row = s / refineSide;
        stratumX[static_cast<std::size_t>(s)] = (column + 0.5) / refineSide;
        stratumY[static_cast<std::size_t>(s)] = (row + 0.5) / refineSide;
    }

    const int blocksX = (width + kBlock - 1) / kBlock;
    const int blocksY = (height + kBlock - 1) / kBlock;
    const std::vector<std::uint8_t> coverage = blockCoverage(data, camera, width, height, kBlock);
    const PrimarySpheres primary = primarySpheres(data, camera, width, height, kBlock);
    const Rgb miss = context.missColor();
    const auto covered = [&](int bx, int by) {
        return coverage[static_cast<std::size_t>(by / kBlock) * blocksX + bx / kBlock] != 0;
    };
    static const SrgbCodes codes;
    const int planeCount = planesFor(data);
    // The bytes of hitIdentity the first pass keeps: all that the scene's identities need.
    const std::uint32_t identityMask =
        planeCount - kColorPlanes >= 4 ? ~0u : (1u << (8 * (planeCount - kColorPlanes))) - 1u;
    // The first pass's planes of a block that sees only the background (its codes, no hit)
    // and their summary; the limit of each plane's spread in a flat summary (flat()).
    __m128i missPlanes[kSummaryPlanes] = {};
    missPlanes[0] = _mm_set1_epi8(static_cast<char>(codes.of(static_cast<float>(miss.r))));
    missPlanes[1] = _mm_set1_epi8(static_cast<char>(codes.of(static_cast<float>(miss.g))));
    missPlanes[2] = _mm_set1_epi8(static_cast<char>(codes.of(static_cast<float>(miss.b))));
    const __m128i missSummary = summarise(missPlanes);
    const auto t16 = static_cast<short>(threshold);
    const __m128i flatLimit = _mm_setr_epi16(t16, t16, t16, 0, 0, 0, 0, 0);

    // The first pass of adaptive sampling, for the whole image (tiles from elsewhere keep
    // their own, of the tile and the blocks around it).
    std::optional<FirstPassMemory> firstMemory;
    FirstPassView whole;
    if (adaptive && !options.nextTile) {
        firstMemory.emplace(static_cast<std::size_t>(blocksX) * static_cast<std::size_t>(blocksY),
                            planeCount);
        whole = firstMemory->view(blocksX);
    }

    // A thread's state for one tile: the packet, the sums of its lanes and the refined pixels'.
    struct TileWork {
        RTCIntersectContext ictx;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[kLanes];
        float sum[PacketOutput::kCount][kLanes];
        PacketOutput out;
        PacketOutput missed;
        std::uint64_t shadowRays = 0;
        int tiles = 0;  // tiles (of a pass) finished, not yet counted in tilesDone
        // Adaptive: each lane's refined pixel (its index in refinedX and refinedY, the image
        // positions of the tile's refined pixels), sample and image position, and those
        // pixels' sums.
        int lanePixel[kLanes];
        int laneSample[kLanes];
        float laneX[kLanes];
        double laneY[kLanes];
        int refinedX[kTile * kTile];
        int refinedY[kTile * kTile];
        // Refinement in a scene of a few spheres: those whose rectangle meets the tile.
        unsigned tileSpheres[PrimarySpheres::kMaxPrimarySpheres];
        int tileSphereCount = 0;
        float refinedSum[PacketOutput::kCount][kTile * kTile];
        // Tiles from elsewhere: the first pass of the tile and one block around it.
        std::uint8_t own[kPlanes][kOwnBlocks * kOwnBlocks * kLanes];
        __m128i ownSummary[kOwnBlocks * kOwnBlocks];
        // The second pass's neighbourhoods: the first pass of the tile and one pixel around
        // it (clamped to the image), and which pixels differ from a neighbour.
        std::uint8_t pad[kPlanes][kTile + 2][kTile + 2];
        TileRow differs[kTile];
        // Two stages: the traced strata's values, in the thread's own buffer (stagedValues):
        // refined pixel i's corner strata at 4i to 4i + 3, its other four at edgeAt[i] to
        // edgeAt[i] + 3 (kZeroSlot's zeros where not traced); each pixel's centre codes and
        // identity (the first pass's) and whether it takes every stratum.
        float* strataValue = nullptr;
        std::uint16_t edgeAt[kTile * kTile];
        std::uint8_t centreCode[kColorPlanes][kTile * kTile];
        std::uint32_t identity[kTile * kTile];
        bool split[kTile * kTile];
    };
    const auto initWork = [&](TileWork& w) {
        if (staged) w.strataValue = stagedValues(channels);
        rtcInitIntersectContext(&w.ictx);
        w.ictx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        initPacket(w.packet);
        w.out.aovs = aovs;
        w.missed.aovs = aovs;
        for (int lane = 0; lane < kLanes; ++lane) w.missed.setMiss(lane, miss, depthCue);
    };
    // Writes channel sums (values[c·stride + index], scaled) to the image and the AOV images;
    // `count` is the samples AOV's value.
    const auto writePixel = [&](int x, int y, const float* values, int stride, int index,
                                float scale, int count) {
        float* p = image.at(x, y);
        for (int c = 0; c < 3; ++c)
            p[c] = values[(PacketOutput::kColor + c) * stride + index] * scale;
        if (!aovs) return;
        for (std::size_t a = 0; a < options.aovs.size(); ++a) {
            bool scalar = false;
            const int channel = aovChannel(options.aovs[a], scalar);
            float* q = (*aovImages)[a].at(x, y);
            for (int c = 0; c < 3; ++c) {
                if (channel == kSamplesChannel)
                    q[c] = static_cast<float>(count);
                else
                    q[c] = channel < 0
                               ? 0.0f
                               : values[(channel + (scalar ? 0 : c)) * stride + index] * scale;
            }
        }
    };
    // Shades the packet's lanes, traced, into w.out.
    const auto shadeTraced = [&](TileWork& w) {
        // (The colour alone by a copy of constant size, inlined: a call took 5 % of S1.)
        if (aovs)
            std::memcpy(w.out.value, w.missed.value, sizeof w.out.value);
        else
            std::memcpy(w.out.value, w.missed.value, sizeof(float) * kLanes * 3);
        context.shadePacket(w.packet, w.valid, w.out, w.shadowRays);
    };
    // Traces and shades the packet's lanes, ready for tracing, into w.out.
    const auto traceReady = [&](TileWork& w) {
        rtcIntersect16(w.valid, data.geometry->scene, &w.ictx, &w.packet);
        shadeTraced(w);
    };
    // The same for primary rays of the block at (bx, by): in a small scene of spheres, the
    // spheres whose rectangle meets the block, in order, by their own callback (coverage.h).
    const auto sphereArguments = [&](TileWork& w) {
        RTCIntersectFunctionNArguments args{};
        args.valid = w.valid;
        args.geometryUserPtr = const_cast<detail::SphereSet*>(primary.spheres);
        args.context = &w.ictx;
        args.rayhit = reinterpret_cast<RTCRayHitN*>(&w.packet);
        args.N = kLanes;
        args.geomID = primary.geomID;
        return args;
    };
    const auto tracePrimary = [&](TileWork& w, int bx, int by) {
        if (primary.spheres == nullptr) return traceReady(w);
        RTCIntersectFunctionNArguments args = sphereArguments(w);
        const double x0 = bx, x1 = bx + kBlock;
        const auto row = static_cast<std::size_t>(by / kBlock);
        for (std::uint32_t at = primary.rowFirst[row]; at < primary.rowFirst[row + 1]; ++at) {
            const std::uint32_t i = primary.rowRects[at];
            const PixelRect& r = primary.rects[i];
            if (r.x1 < x0 || r.x0 > x1) continue;  // the row's rectangles meet its y range
            args.primID = primary.prims[i];
            primary.intersect(&args);
        }
        shadeTraced(w);
    };
    // The spheres whose rectangle meets tile t, in order, into w.tileSpheres (a scene of a
    // few spheres).
    const auto spheresInTile = [&](TileWork& w, const RenderTile& t) {
        w.tileSphereCount = 0;
        for (std::size_t i = 0; i < primary.rects.size(); ++i) {
            const PixelRect& rect = primary.rects[i];
            if (rect.x1 < t.x0 || rect.x0 > t.x1 || rect.y1 < t.y0 || rect.y0 > t.y1) continue;
            w.tileSpheres[w.tileSphereCount++] = primary.prims[i];
        }
    };
    // The same for lanes anywhere in a tile whose rays are set but not their hits (adaptive
    // refinement's): the spheres whose rectangle meets the tile (spheresInTile).
    const auto traceInTile = [&](TileWork& w) {
        resetPacketHits(w.packet);
        if (primary.spheres == nullptr) return traceReady(w);
        RTCIntersectFunctionNArguments args = sphereArguments(w);
        for (int i = 0; i < w.tileSphereCount; ++i) {
            args.primID = w.tileSpheres[i];
            primary.intersect(&args);
        }
        shadeTraced(w);
    };
    // The sums of `side`×`side` stratified samples of the block at (bx, by), its lanes inside
    // [0, x1) × [0, y1) valid: w.sum, or w.out's values where one sample without AOVs is
    // summed (writeBlock adds the +0 of the sum's start).
    const auto traceBlock = [&](TileWork& w, int bx, int by, int x1, int y1,
                                int side) -> const float(*)[kLanes] {
        const bool direct = side == 1 && !aovs;
        if (!direct)
            for (int c = 0; c < channels; ++c)
                for (int lane = 0; lane < kLanes; ++lane) w.sum[c][lane] = 0.0f;
        if (bx + kBlock <= x1 && by + kBlock <= y1) {
            std::fill(std::begin(w.valid), std::end(w.valid), -1);  // a whole block
        } else {
            for (int lane = 0; lane < kLanes; ++lane)
                w.valid[lane] = (bx + lane % kBlock < x1 && by + lane / kBlock < y1) ? -1 : 0;
        }
        for (int sy = 0; sy < side; ++sy) {
            for (int sx = 0; sx < side; ++sx) {
                // Stratified k×k: sample (sx, sy) at the centre of its stratum.
                const double ox = (sx + 0.5) / side;
                const double oy = (sy + 0.5) / side;
                primaryRays(camera, context.isa(), bx, by, ox, oy, w.packet);
                tracePrimary(w, bx, by);
                if (direct) return w.out.value;

                for (int c = 0; c < channels; ++c)
                    for (int lane = 0; lane < kLanes; ++lane)
                        w.sum[c][lane] += w.out.value[c][lane];
            }
        }
        return w.sum;
    };
    const auto stopped = [&] {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) cancelled = true;
        return cancelled.load(std::memory_order_relaxed);
    };
    // Adds a thread's finished tiles and shadow rays to the totals, 16 tiles at a time (and
    // all at the end of a run), reporting progress at each 64 tiles and at the end.
    const auto countTiles = [&](TileWork& w, bool all) {
        if (w.tiles == 0 || (!all && w.tiles < 16)) return;
        shadowRaysTraced += w.shadowRays;
        w.shadowRays = 0;
        const int n = w.tiles;
        w.tiles = 0;
        const int done = tilesDone.fetch_add(n) + n;
        if (options.progress && ((done - n) / 64 != done / 64 || done == passes * tileCount)) {
            const std::lock_guard lock(progressMutex);
            options.progress(static_cast<double>(done) / (passes * tileCount));
        }
    };
    const auto finishTile = [&](TileWork& w, int tile, bool last) {
        if (last && options.tileDone) options.tileDone(tile);
        ++w.tiles;
        countTiles(w, false);
    };

    // Writes a block's lanes (all lane 0's value where `one`), clipped to [0, x1) × [0, y1):
    // the colour row by row, then the AOVs pixel by pixel (`count`: the samples AOV's value).
    const auto writeBlock = [&](const float(*values)[kLanes], int bx, int by, int x1, int y1,
                                float scale, bool one, int count) {
        const int w = std::min(kBlock, x1 - bx);
        const int h = std::min(kBlock, y1 - by);
        // (A sum plus +0 is itself: it is never −0. Lanes shaded once, the values of one sample,
        // take the +0 here that the sum would have added.)
        const __m128 zero = _mm_setzero_ps();
        const __m128 times = _mm_set1_ps(scale);
        const float* r = values[PacketOutput::kColor];
        const float* g = values[PacketOutput::kColor + 1];
        const float* b = values[PacketOutput::kColor + 2];
        for (int row = 0; row < h; ++row) {
            float* p = image.at(bx, by + row);
            if (w == kBlock && one) {
                storeRgb4(p, _mm_set1_ps(r[0] * scale), _mm_set1_ps(g[0] * scale),
                          _mm_set1_ps(b[0] * scale));
                continue;
            }
            if (w == kBlock) {
                const auto at = static_cast<std::size_t>(row) * kBlock;
                const auto lanes = [&](const float* c) {
                    return _mm_mul_ps(_mm_add_ps(_mm_loadu_ps(c + at), zero), times);
                };
                storeRgb4(p, lanes(r), lanes(g), lanes(b));
                continue;
            }
            for (int i = 0; i < w; ++i) {
                const int lane = one ? 0 : row * kBlock + i;
                for (int c = 0; c < 3; ++c) {
                    const float v = values[PacketOutput::kColor + c][lane];
                    p[3 * i + c] = (one ? v : v + 0.0f) * scale;
                }
            }
        }
        if (!aovs) return;
        for (int row = 0; row < h; ++row)
            for (int i = 0; i < w; ++i)
                writePixel(bx + i, by + row, &values[0][0], kLanes, one ? 0 : row * kBlock + i,
                           scale, count);
    };

    // Uniform sampling: every pixel k×k.
    const auto uniformTile = [&](TileWork& w, int tile) {
        if (stopped()) return;
        const auto [x0, y0, x1, y1] = renderTileRect(width, height, tile);
        for (int by = y0; by < y1; by += kBlock) {
            // Within a tile too: at many samples per pixel one tile can take long.
            if (stopped()) return;
            for (int bx = x0; bx < x1; bx += kBlock) {
                if (!covered(bx, by)) {
                    // No object's bounds reach this block: background only, nothing to trace.
                    writeBlock(w.missed.value, bx, by, x1, y1, 1.0f, true, k * k);
                    continue;
                }
                writeBlock(traceBlock(w, bx, by, x1, y1, k), bx, by, x1, y1,
                           1.0f / static_cast<float>(k * k), false, k * k);
            }
        }
        finishTile(w, tile, true);
    };

    // Stores a block's planes and their summary into `view`.
    const auto storeBlock = [&](const FirstPassView& view, int bx, int by,
                                const __m128i(&planes)[kSummaryPlanes], __m128i summary) {
        const std::size_t block = view.block(bx, by);
        for (int c = 0; c < planeCount; ++c)
            _mm_storeu_si128(reinterpret_cast<__m128i*>(view.plane[c] + block * view.blockStride),
                             planes[c]);
        view.summary[block] = summary;
    };
    // Adaptive, first pass: one sample per pixel of the blocks in [bx0, bx1) × [by0, by1),
    // into `view`, and into the image inside `write` (the tile's own pixels). A block's
    // sample is the same whichever tile traces it: the block and its valid lanes are.
    const auto firstPass = [&](TileWork& w, const FirstPassView& view, int bx0, int by0, int bx1,
                               int by1, const RenderTile& write) {
        for (int by = by0; by < by1; by += kBlock) {
            for (int bx = bx0; bx < bx1; bx += kBlock) {
                // Blocks are inside the tile written or wholly outside it (tiles are whole
                // blocks), and clipped to the image.
                const bool inside =
                    bx >= write.x0 && bx < write.x1 && by >= write.y0 && by < write.y1;
                if (!covered(bx, by)) {
                    // The background's codes and no hit.
                    storeBlock(view, bx, by, missPlanes, missSummary);
                    if (inside) writeBlock(w.missed.value, bx, by, width, height, 1.0f, true, 1);
                    continue;
                }
                const float(*values)[kLanes] = traceBlock(w, bx, by, width, height, 1);
                // The block's planes (a code is the same of −0 and +0); lanes outside the image
                // are the background's, missed, and count in the summary as if they were pixels
                // (which only ever makes it less flat).
                static_assert(kLanes == 16);
                // One primitive hit by every lane (inside an object) is one identity.
                const auto sameAsFirst = [](const unsigned* ids) {
                    const __m128i first = _mm_set1_epi32(static_cast<int>(ids[0]));
                    __m128i same = _mm_set1_epi32(-1);
                    for (int q = 0; q < kLanes; q += 4)
                        same = _mm_and_si128(
                            same,
                            _mm_cmpeq_epi32(
                                _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + q)), first));
                    return _mm_movemask_epi8(same) == 0xffff;
                };
                const bool one = sameAsFirst(w.packet.hit.geomID) &&
                                 sameAsFirst(w.packet.hit.primID) &&
                                 sameAsFirst(w.packet.hit.instID[0]);
                if (one && w.packet.hit.geomID[0] == RTC_INVALID_GEOMETRY_ID) {
                    // Every lane missed (a corner of a sphere's rectangle): the background's
                    // values, so its codes, and no hit, as a block no object's bounds reach.
                    storeBlock(view, bx, by, missPlanes, missSummary);
                    if (inside) writeBlock(values, bx, by, width, height, 1.0f, false, 1);
                    continue;
                }
                __m128i planes[kSummaryPlanes] = {};
                alignas(16) std::uint8_t colour[kColorPlanes][kLanes];
                codes.ofLanes(context.isa(), values + PacketOutput::kColor, kColorPlanes, colour);
                for (int c = 0; c < kColorPlanes; ++c)
                    planes[c] = _mm_load_si128(reinterpret_cast<const __m128i*>(colour[c]));
                if (one) {
                    const std::uint32_t hit = hitIdentity(data, w.packet, 0);
                    for (int b = 0; b < planeCount - kColorPlanes; ++b)
                        planes[kColorPlanes + b] = _mm_set1_epi8(static_cast<char>(hit >> (8 * b)));
                } else {
                    alignas(16) std::uint32_t hit[kLanes];
                    for (int lane = 0; lane < kLanes; ++lane)
                        hit[lane] = w.valid[lane] ? hitIdentity(data, w.packet, lane) : 0u;
                    // Byte b of the 16 identities: 4 at a time shifted down and masked, then
                    // packed (without saturating: each is below 256).
                    for (int b = 0; b < planeCount - kColorPlanes; ++b) {
                        __m128i q[4];
                        for (std::size_t i = 0; i < 4; ++i)
                            q[i] = _mm_and_si128(
                                _mm_srl_epi32(
                                    _mm_load_si128(reinterpret_cast<const __m128i*>(hit + 4 * i)),
                                    _mm_cvtsi32_si128(8 * b)),
                                _mm_set1_epi32(0xff));
                        planes[kColorPlanes + b] = _mm_packus_epi16(_mm_packs_epi32(q[0], q[1]),
                                                                    _mm_packs_epi32(q[2], q[3]));
                    }
                }
                storeBlock(view, bx, by, planes, summarise(planes));
                if (inside) writeBlock(values, bx, by, width, height, 1.0f, false, 1);
            }
        }
    };

    // Adaptive, second pass: the tile's pixels whose first sample differs from a neighbour's
    // (in `view`, which holds the tile and the pixels around it) get refineSide² samples.
    const auto refineTile = [&](TileWork& w, const FirstPassView& view, int tile) {
        const RenderTile r = renderTileRect(width, height, tile);
        const int bx0 = r.x0 / kBlock, by0 = r.y0 / kBlock;
        const int nx = (r.x1 - r.x0 + kBlock - 1) / kBlock;
        const int ny = (r.y1 - r.y0 + kBlock - 1) / kBlock;
        // The tile's blocks that some object's bounds reach: bit kTile / kBlock · row + column.
        static_assert(kTile / kBlock == 4);
        unsigned coveredBlocks = 0;
        for (int j = 0; j < ny; ++j) {
            const std::uint8_t* row =
                &coverage[static_cast<std::size_t>(by0 + j) * static_cast<std::size_t>(blocksX) +
                          static_cast<std::size_t>(bx0)];
            for (int i = 0; i < nx; ++i)
                if (row[i] != 0) coveredBlocks |= 1u << (4 * j + i);
        }
        // Where no object's bounds reach, every sample is the background: nothing to refine.
        if (coveredBlocks == 0) return;
        {
            // Nor where each of the tile's blocks is flat with the 8 around it (those in the
            // image): their summaries' maxima of 3 blocks across, then of 3 rows of those.
            const auto summary = [&](int bx, int by) {
                return view.summary[view.block(std::clamp(bx, 0, blocksX - 1) * kBlock,
                                               std::clamp(by, 0, blocksY - 1) * kBlock)];
            };
            __m128i across[kTile / kBlock + 2][kTile / kBlock];
            for (int j = 0; j < ny + 2; ++j)
                for (int i = 0; i < nx; ++i)
                    across[j][i] = _mm_max_epu8(_mm_max_epu8(summary(bx0 + i - 1, by0 + j - 1),
                                                             summary(bx0 + i, by0 + j - 1)),
                                                summary(bx0 + i + 1, by0 + j - 1));
            bool allFlat = true;
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    allFlat =
                        allFlat && flat(_mm_max_epu8(_mm_max_epu8(across[j][i], across[j + 1][i]),
                                                     across[j + 2][i]),
                                        flatLimit);
            if (allFlat) return;
        }
        // The neighbourhoods, plane by plane: rows py = 0 to kTile + 1 (the image's y0 − 1 to
        // y0 + kTile, clamped) of the kTile pixels of the tile's columns, the pixel left of
        // each row at side[leftAt[py]] and the one right at side[rightAt[py]]; beyond the image
        // a pixel is its own neighbour (no difference). A whole tile's rows are its blocks'
        // planes transposed (4 blocks, a row each in 4 bytes, to 4 rows of 16 bytes); one cut
        // by the image's right edge is padded first.
        const bool wholeRows = r.x0 + kTile <= width;
        std::size_t leftAt[kTile + 2], rightAt[kTile + 2];
        if (wholeRows) {
            for (int py = 0; py < kTile + 2; ++py) {
                const int y = std::clamp(r.y0 - 1 + py, 0, height - 1);
                leftAt[py] = view.at(std::max(r.x0 - 1, 0), y);
                rightAt[py] = view.at(std::min(r.x0 + kTile, width - 1), y);
            }
        } else {
            for (int py = 0; py < kTile + 2; ++py) {
                const int y = std::clamp(r.y0 - 1 + py, 0, height - 1);
                for (int px = 0; px < kTile + 2; ++px) {
                    const std::size_t i = view.at(std::clamp(r.x0 - 1 + px, 0, width - 1), y);
                    for (int c = 0; c < planeCount; ++c) w.pad[c][py][px] = view.plane[c][i];
                }
                leftAt[py] = static_cast<std::size_t>(py) * (kTile + 2);
                rightAt[py] = leftAt[py] + kTile + 1;
            }
        }
        // Rows y to y + 3 of the tile's columns, from the 4 blocks of a row (contiguous).
        const auto blockRows = [&](const std::uint8_t* plane, int y, __m128i* out) {
            const std::size_t step = view.blockStride;
            const std::uint8_t* b = plane + view.block(r.x0, y) * step;
            const __m128i b0 = loadRow(b), b1 = loadRow(b + step);
            const __m128i b2 = loadRow(b + 2 * step), b3 = loadRow(b + 3 * step);
            const __m128i rows01Left = _mm_unpacklo_epi32(b0, b1);
            const __m128i rows01Right = _mm_unpacklo_epi32(b2, b3);
            const __m128i rows23Left = _mm_unpackhi_epi32(b0, b1);
            const __m128i rows23Right = _mm_unpackhi_epi32(b2, b3);
            out[0] = _mm_unpacklo_epi64(rows01Left, rows01Right);
            out[1] = _mm_unpackhi_epi64(rows01Left, rows01Right);
            out[2] = _mm_unpacklo_epi64(rows23Left, rows23Right);
            out[3] = _mm_unpackhi_epi64(rows23Left, rows23Right);
        };
        // Row y alone: its 4 bytes in each of the 4 blocks.
        const auto oneRow = [&](const std::uint8_t* plane, int y) {
            const std::uint8_t* b = plane + view.at(r.x0, y);
            std::int32_t part[4];
            for (int j = 0; j < 4; ++j) std::memcpy(&part[j], b + j * view.blockStride, 4);
            return _mm_setr_epi32(part[0], part[1], part[2], part[3]);
        };
        const int rowsInside = r.y1 - r.y0;
        const auto rowsOf = [&](int c, __m128i(&rows)[kTile + 2]) {
            if (!wholeRows) {
                for (int py = 0; py < kTile + 2; ++py) rows[py] = loadRow(&w.pad[c][py][1]);
                return;
            }
            for (int ty = 0; ty < rowsInside; ty += kBlock)
                blockRows(view.plane[c], r.y0 + ty, rows + 1 + ty);
            for (int ty = rowsInside; ty < kTile; ++ty) rows[1 + ty] = rows[rowsInside];
            rows[0] = r.y0 > 0 ? oneRow(view.plane[c], r.y0 - 1) : rows[1];
            rows[kTile + 1] =
                r.y0 + kTile < height ? oneRow(view.plane[c], r.y0 + kTile) : rows[kTile];
        };
        // A pixel differs where one of its 8 neighbours hit another object or material, or
        // is more than `threshold` codes away in a channel. By rows of 16 pixels in SSE2
        // registers, a plane at a time: the largest and smallest value of each pixel's 3×3
        // neighbourhood, itself included (of three pixels across, each row shifted a pixel
        // either way with the pixel beside the tile shifted in, then of three rows), so that
        // max |a − b| over the neighbours b is max(largest − a, a − smallest), as saturated
        // subtractions. A colour channel's is compared with the limit at the end; an identity
        // byte differs where either is not 0.
        struct Across {
            __m128i centre, largest, smallest;  // lane x: the pixel at x, the extremes of x ± 1
        };
        const auto rowOf = [&](__m128i c, std::uint8_t leftPixel, std::uint8_t rightPixel) {
            const __m128i west = _mm_or_si128(_mm_slli_si128(c, 1), _mm_cvtsi32_si128(leftPixel));
            const __m128i east = _mm_or_si128(_mm_srli_si128(c, 1),
                                              _mm_slli_si128(_mm_cvtsi32_si128(rightPixel), 15));
            return Across{c, _mm_max_epu8(_mm_max_epu8(west, c), east),
                          _mm_min_epu8(_mm_min_epu8(west, c), east)};
        };
        __m128i largest[kTile], bits[kTile];
        for (int ty = 0; ty < kTile; ++ty) largest[ty] = bits[ty] = _mm_setzero_si128();
        for (int c = 0; c < planeCount; ++c) {
            __m128i rows[kTile + 2];
            rowsOf(c, rows);
            const std::uint8_t* side = wholeRows ? view.plane[c] : &w.pad[c][0][0];
            const auto across = [&](int py) {
                return rowOf(rows[py], side[leftAt[py]], side[rightAt[py]]);
            };
            Across above = across(0);
            Across here = across(1);
            for (int ty = 0; ty < kTile; ++ty) {
                const Across below = across(ty + 2);
                const __m128i a = here.centre;
                const __m128i hi =
                    _mm_max_epu8(_mm_max_epu8(above.largest, here.largest), below.largest);
                const __m128i lo =
                    _mm_min_epu8(_mm_min_epu8(above.smallest, here.smallest), below.smallest);
                const __m128i up = _mm_subs_epu8(hi, a);
                const __m128i down = _mm_subs_epu8(a, lo);
                if (c < kColorPlanes)
                    largest[ty] = _mm_max_epu8(largest[ty], _mm_max_epu8(up, down));
                else
                    bits[ty] = _mm_or_si128(bits[ty], _mm_or_si128(up, down));
                above = here;
                here = below;
            }
        }
        const __m128i limit = _mm_set1_epi8(static_cast<char>(threshold));
        const __m128i zero = _mm_setzero_si128();
        for (int ty = 0; ty < kTile; ++ty) {
            // Over the limit: largest − limit (saturated) is not 0; then either is not 0.
            const __m128i same =
                _mm_and_si128(_mm_cmpeq_epi8(_mm_subs_epu8(largest[ty], limit), zero),
                              _mm_cmpeq_epi8(bits[ty], zero));
            w.differs[ty] = reinterpret_cast<TileRow>(_mm_xor_si128(same, _mm_set1_epi8(-1)));
        }
        // The tile's pixels inside the image, of blocks some object's bounds reach: a mask
        // for each row of blocks.
        TileRow inside[kTile / kBlock] = {};
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                if ((coveredBlocks >> (4 * j + i) & 1u) != 0)
                    for (int x = kBlock * i; x < std::min(kBlock * (i + 1), r.x1 - r.x0); ++x)
                        inside[j][x] = 0xff;
        // In row order, each row's pixels left to right (their bytes are 0 or 0xff).
        int count = 0;
        for (int ty = 0; ty < r.y1 - r.y0; ++ty) {
            const TileRow m = w.differs[ty] & inside[ty / kBlock];
            auto row = static_cast<unsigned>(_mm_movemask_epi8(reinterpret_cast<__m128i>(m)));
            for (; row != 0; row &= row - 1) {
                w.refinedX[count] = r.x0 + std::countr_zero(row);
                w.refinedY[count++] = r.y0 + ty;
            }
        }
        if (count == 0) return;
        if (primary.spheres != nullptr) spheresInTile(w, r);
        // The refined pixels' first samples, which their sums take at the end: on their way
        // from memory while the strata are traced (the first pass wrote them long before).
        for (int i = 0; i < count; ++i)
            _mm_prefetch(reinterpret_cast<const char*>(image.at(w.refinedX[i], w.refinedY[i])),
                         _MM_HINT_T0);
        refinedPixels += static_cast<std::uint64_t>(count);
        if (!staged || aovs)  // (else each pixel's sums start in registers)
            for (int c = 0; c < channels; ++c)
                for (int i = 0; i < count; ++i) w.refinedSum[c][i] = 0.0f;
        constexpr int kRefined = kTile * kTile;
        // The first pass's sample of refined pixel i (the centre stratum's), added to its sums.
        const auto addCentre = [&](int i) {
            const int x = w.refinedX[i], y = w.refinedY[i];
            const float* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) w.refinedSum[PacketOutput::kColor + c][i] += p[c];
            if (!aovs) return;
            for (std::size_t a = 0; a < options.aovs.size(); ++a) {
                bool scalar = false;
                const int channel = aovChannel(options.aovs[a], scalar);
                if (channel < 0) continue;
                const float* q = (*aovImages)[a].at(x, y);
                for (int c = 0; c < (scalar ? 1 : 3); ++c) w.refinedSum[channel + c][i] += q[c];
            }
        };
        int lanes = 0;
        // Traces the first `lanes` lanes, their rays at (w.laneX, w.laneY).
        const auto tracePacket = [&] {
            std::memcpy(w.valid, kFirstLanesValid + kLanes - lanes, sizeof w.valid);
            // The rays as rawRays4 computes a block's (the same floats).
            raysAt(camera, context.isa(), lanes, w.laneX, w.laneY, w.packet);
            traceInTile(w);
        };
        // One stage: traces the lanes set so far and adds them to their pixels' sums in sample
        // order (a pixel's samples are summed in the order uniform sampling sums them).
        const auto flush = [&] {
            tracePacket();
            for (int lane = 0; lane < lanes; ++lane) {
                const int i = w.lanePixel[lane];
                const int sample = w.laneSample[lane];
                if (keepCentre && sample == centre + 1) addCentre(i);
                for (int c = 0; c < channels; ++c) w.refinedSum[c][i] += w.out.value[c][lane];
            }
            lanes = 0;
        };
        // Sample `sample` (stratum (sample % k, sample / k), at its centre) of refined pixel i.
        const auto addSample = [&](int i, int sample) {
            const auto s = static_cast<std::size_t>(sample);
            w.laneX[lanes] = static_cast<float>(w.refinedX[i] + stratumX[s]);
            w.laneY[lanes] = w.refinedY[i] + stratumY[s];
            w.lanePixel[lanes] = i;
            w.laneSample[lanes] = sample;
            if (++lanes == kLanes) flush();
        };
        if (!staged) {
            for (int i = 0; i < count; ++i) {
                if (stopped()) return;
                for (int sample = 0; sample < refineCount; ++sample)
                    if (!keepCentre || sample != centre) addSample(i, sample);
            }
            if (lanes > 0) flush();
            refinedRays += static_cast<std::uint64_t>(count) *
                           static_cast<std::uint64_t>(refineCount - (keepCentre ? 1 : 0));
            const float invSamples = 1.0f / static_cast<float>(refineCount);
            for (int i = 0; i < count; ++i)
                writePixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i,
                           invSamples, refineCount);
            return;
        }
        // Two stages: the four corner strata, then the four others where the five samples
        // (the centre's included) differ as neighbours do for the first pass. Each stage's
        // packets take 4 pixels, lane 4j + k stratum k (of kCorners, then of kEdges) of the
        // packet's pixel j.
        static_assert(kLanes == 16 && kStrataSlots >= 2 * 4 * kTile * kTile);
        for (int i = 0; i < count; ++i) {
            const std::size_t at = view.at(w.refinedX[i], w.refinedY[i]);
            for (int c = 0; c < kColorPlanes; ++c) w.centreCode[c][i] = view.plane[c][at];
            std::uint32_t identity = 0;
            for (int b = 0; b < planeCount - kColorPlanes; ++b)
                identity |= std::uint32_t{view.plane[kColorPlanes + b][at]} << (8 * b);
            w.identity[i] = identity;
        }
        // Traces strata `strata` of the pixels first[0 .. n) (n ≤ 4) into strataValue at `to`.
        const auto traceStrata = [&](const int* first, int n, const int(&strata)[4],
                                     std::size_t to) {
            for (int j = 0; j < n; ++j)
                for (int q = 0; q < 4; ++q) {
                    const auto sample = static_cast<std::size_t>(strata[q]);
                    w.laneX[4 * j + q] =
                        static_cast<float>(w.refinedX[first[j]] + stratumX[sample]);
                    w.laneY[4 * j + q] = w.refinedY[first[j]] + stratumY[sample];
                }
            lanes = 4 * n;
            tracePacket();
            for (int c = 0; c < channels; ++c)
                std::memcpy(w.strataValue + static_cast<std::size_t>(c) * kStrataStride + to,
                            w.out.value[c], sizeof w.out.value[c]);
        };
        if (stopped()) return;
        int pixels[kTile * kTile];  // the pixels of a stage, in order
        for (int i = 0; i < count; ++i) pixels[i] = i;
        for (int p = 0; p < count; p += 4) {
            const int n = std::min(4, count - p);
            traceStrata(pixels + p, n, kCorners, 4 * static_cast<std::size_t>(p));
            // Pixel j splits where its corners' codes and its centre's span more than the
            // threshold in a channel (the extremes of each lane group of 4, in its first byte),
            // or a corner hit another object or material than the centre.
            alignas(16) std::uint8_t code[kColorPlanes][kLanes];
            codes.ofLanes(context.isa(), w.out.value + PacketOutput::kColor, kColorPlanes, code);
            __m128i over = _mm_setzero_si128();
            for (int c = 0; c < kColorPlanes; ++c) {
                const __m128i v = _mm_load_si128(reinterpret_cast<const __m128i*>(code[c]));
                __m128i lo = _mm_min_epu8(v, _mm_srli_epi32(v, 8));
                lo = _mm_min_epu8(lo, _mm_srli_epi32(lo, 16));
                __m128i hi = _mm_max_epu8(v, _mm_srli_epi32(v, 8));
                hi = _mm_max_epu8(hi, _mm_srli_epi32(hi, 16));
                alignas(16) std::int32_t centres[4] = {};
                for (int j = 0; j < n; ++j) centres[j] = w.centreCode[c][p + j];
                const __m128i centreCodes =
                    _mm_load_si128(reinterpret_cast<const __m128i*>(centres));
                lo = _mm_min_epu8(lo, centreCodes);
                hi = _mm_max_epu8(hi, centreCodes);
                over = _mm_or_si128(over, _mm_subs_epu8(_mm_subs_epu8(hi, lo), limit));
            }
            alignas(16) std::uint8_t overBytes[kLanes];
            _mm_store_si128(reinterpret_cast<__m128i*>(overBytes), over);
            // (A lane that hit what the lane before it hit has its identity.)
            int identityLane = -1;
            std::uint32_t identity = 0;
            const RTCHit16& hit = w.packet.hit;
            for (int j = 0; j < n; ++j) {
                const int i = p + j;
                w.split[i] = overBytes[4 * static_cast<std::size_t>(j)] != 0;
                for (int lane = 4 * j; lane < 4 * j + 4 && !w.split[i]; ++lane) {
                    if (identityLane < 0 || hit.geomID[lane] != hit.geomID[identityLane] ||
                        hit.primID[lane] != hit.primID[identityLane] ||
                        hit.instID[0][lane] != hit.instID[0][identityLane])
                        identity = hitIdentity(data, w.packet, lane) & identityMask;
                    identityLane = lane;
                    w.split[i] = identity != w.identity[i];
                }
            }
        }
        if (stopped()) return;
        // The pixels split, in order; their edge strata after the corners' packets.
        int splitCount = 0;
        const std::size_t edgesFrom = 16 * static_cast<std::size_t>((count + 3) / 4);
        for (int i = 0; i < count; ++i) {
            w.edgeAt[i] = static_cast<std::uint16_t>(
                w.split[i] ? edgesFrom + 4 * static_cast<std::size_t>(splitCount) : kZeroSlot);
            if (w.split[i]) pixels[splitCount++] = i;
        }
        for (int p = 0; p < splitCount; p += 4)
            traceStrata(pixels + p, std::min(4, splitCount - p), kEdges,
                        edgesFrom + 4 * static_cast<std::size_t>(p));
        refinedRays += 4u * static_cast<std::uint64_t>(count + splitCount);
        // The sums in stratum order, the centre's sample from the first pass. (The strata not
        // traced add the zeros: a sum plus +0 is itself, never −0.) Sample s of pixel i is at
        // 4i + kStratumAt[s] (a corner) or edgeAt[i] + kStratumAt[s] − 4 (another).
        static constexpr int kStratumAt[9] = {0, 4, 1, 5, -1, 6, 2, 7, 3};
        static_assert(PacketOutput::kColor == 0);
        const auto slotOf = [&](int i, int sample) {
            const int at = kStratumAt[sample];
            return static_cast<std::size_t>(at < 4 ? 4 * i + at : w.edgeAt[i] + at - 4);
        };
        for (int i = 0; i < count && !aovs; ++i) {
            // The colour alone: each pixel's three sums from 0 in registers.
            const float* centreValue = image.at(w.refinedX[i], w.refinedY[i]);
            const float* values = w.strataValue;
            float sum[3] = {0.0f, 0.0f, 0.0f};
            for (int sample = 0; sample < 9; ++sample) {
                if (sample == 4) {
                    for (int c = 0; c < 3; ++c) sum[c] += centreValue[c];
                    continue;
                }
                const std::size_t at = slotOf(i, sample);
                for (int c = 0; c < 3; ++c) sum[c] += values[c * kStrataStride + at];
            }
            for (int c = 0; c < 3; ++c) w.refinedSum[c][i] = sum[c];
        }
        for (int sample = 0; sample < 9 && aovs; ++sample) {
            for (int i = 0; i < count; ++i) {
                if (sample == 4) {
                    addCentre(i);
                    continue;
                }
                const float* values = w.strataValue + slotOf(i, sample);
                for (int c = 0; c < channels; ++c)
                    w.refinedSum[c][i] += values[static_cast<std::size_t>(c) * kStrataStride];
            }
        }
        for (int i = 0; i < count; ++i) {
            const int n = w.split[i] ? refineCount : kAdaptiveFirstStage;
            writePixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i,
                       1.0f / static_cast<float>(n), n);
        }
    };

    // Adaptive, the whole image: the first pass over every tile, then the second.
    const auto firstPassTile = [&](TileWork& w, int tile) {
        if (stopped()) return;
        const RenderTile r = renderTileRect(width, height, tile);
        firstPass(w, whole, r.x0, r.y0, r.x1, r.y1, r);
        finishTile(w, tile, false);
    };
    const auto refineWholeTile = [&](TileWork& w, int tile) {
        if (stopped()) return;
        refineTile(w, whole, tile);
        finishTile(w, tile, true);
    };
    // Adaptive, tiles from elsewhere: both passes, the first over the tile and the blocks
    // around it (the neighbours of its edge pixels), as the whole image's would trace them.
    const auto adaptiveOwnTile = [&](TileWork& w, int tile) {
        if (stopped()) return;
        const RenderTile r = renderTileRect(width, height, tile);
        const int bx0 = std::max(r.x0 - kBlock, 0);
        const int by0 = std::max(r.y0 - kBlock, 0);
        const int bx1 = std::min(r.x1 + kBlock, width);
        const int by1 = std::min(r.y1 + kBlock, height);
        FirstPassView own;
        for (int c = 0; c < kPlanes; ++c) own.plane[c] = w.own[c];
        own.summary = w.ownSummary;
        own.bx0 = bx0 / kBlock;
        own.by0 = by0 / kBlock;
        own.blocksX = kOwnBlocks;
        firstPass(w, own, bx0, by0, bx1, by1, r);
        ++w.tiles;
        refineTile(w, own, tile);
        finishTile(w, tile, true);
    };

    // Renders tiles with renderTile(work, tile), one TileWork for a run of tiles.
    const auto forEachTile = [&](const auto& renderTile) {
        if (options.nextTile) {
            // Tiles handed out from elsewhere: as many takers as the arena has threads.
            const int takers = tbb::this_task_arena::max_concurrency();
            tbb::parallel_for(0, takers, [&](int) {
                TileWork w;
                initWork(w);
                for (int t = options.nextTile(); t >= 0 && !cancelled; t = options.nextTile())
                    renderTile(w, t);
                countTiles(w, true);
            });
            return;
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, tileCount),
                          [&](const tbb::blocked_range<int>& r) {
                              TileWork w;
                              initWork(w);
                              for (int t = r.begin(); t != r.end(); ++t) renderTile(w, t);
                              countTiles(w, true);
                          });
    };
    const auto run = [&] {
        if (!adaptive) {
            forEachTile(uniformTile);
        } else if (options.nextTile) {
            forEachTile(adaptiveOwnTile);
        } else {
            forEachTile(firstPassTile);
            if (!cancelled) forEachTile(refineWholeTile);
        }
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(run);
    } else {
        run();
    }
    if (cancelled) throw Error("interrupted");

    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
        stats->refinedPixels = refinedPixels;
        stats->primaryRays =
            adaptive ? pixels + refinedRays : pixels * static_cast<std::uint64_t>(k * k);
        stats->shadowRays = shadowRaysTraced;
    }
}

}  // namespace illum
