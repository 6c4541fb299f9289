// SPDX-License-Identifier: Apache-2.0
#pragma once

// Writing images: .png (8-bit, clamped, sRGB or linear), .exr (OpenEXR, float) and .pfm
// (float). Every write is atomic: the image goes to a temporary file beside the target,
// which is renamed into place only when complete.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "illum/image/aov.h"
#include "illum/image/image.h"
#include "illum/image/srgb.h"

namespace illum {

/// The formats by file extension.
enum class ImageFormat { png, exr, pfm };

/// The format for `path`'s extension; throws Error for an unknown one.
ImageFormat imageFormatFor(const std::string& path);

/// Writes `image` to `path` in the format its extension names; throws Error on failure, and
/// then leaves nothing under `path` (a previous file there stays as it was). `fastPng`: a
/// PNG is compressed at zlib's fastest level, unfiltered (an animation's frames: the same
/// pixels in about half the time, in a larger file).
void writeImage(const Image& image, const std::string& path, Encoding encoding,
                bool fastPng = false);

/// pngBytes (not fast) for an image still being rendered (into `image`, at its final size), on
/// a thread beside the render's: each row is converted and encoded once `waitForRow(y)`
/// returns, which it does when row y is final (TileRowsInOrder::waitForRow). When it returns
/// false (the render stopped or failed), throws Error("interrupted"). The bytes are those
/// writeImage writes; writeFileBytes writes them once the render is known to be complete.
std::string pngBytesAsRendered(const Image& image, Encoding encoding,
                               const std::function<bool(int)>& waitForRow);

/// Writes `bytes` (an encoded image) to `path`, atomically like writeImage.
void writeFileBytes(const std::string& path, const std::string& bytes);

/// Writes `layers` (name → image, all the same size) as one multi-layer OpenEXR file: the
/// channels of layer L are L.R, L.G, L.B; atomic like writeImage.
void writeExrLayers(const std::vector<std::pair<std::string, const Image*>>& layers,
                    const std::string& path);

/// Writes 8-bit RGB rows (top first) as a PNG at `path`, atomically, tagged sRGB if `srgb`.
void writePng8(const std::vector<std::uint8_t>& rgb, int width, int height, const std::string& path,
               bool srgb);

/// 8-bit RGB rows (top first) as the bytes of a PNG file, tagged sRGB if `srgb`.
std::string png8Bytes(const std::vector<std::uint8_t>& rgb, int width, int height, bool srgb);

/// The PNG file writeImage would write, as bytes (a viewer's response); `fast`: the same
/// pixels, compressed less (a viewer's live frames).
std::string pngBytes(const Image& image, Encoding encoding, bool fast = false);

/// 8-bit AOVs of data rather than colour are written linearly and mapped into [0, 1]: normals
/// as (N + 1)/2, depth and samples divided by the image's largest.
void prepareAovForPng(Aov aov, Image& image, Encoding& encoding);

}  // namespace illum
