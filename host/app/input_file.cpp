// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/input_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "saccade/error.hpp"
#include "saccade/pipeline.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

using Bytes = std::vector<unsigned char>;

std::string lower_case(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

Bytes read_bytes(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw Error(std::string("cannot be read: ") + std::strerror(errno));
    return Bytes(std::istreambuf_iterator<char>(file), {});
}

bool starts_with(const Bytes& bytes, std::initializer_list<unsigned char> signature) {
    return bytes.size() >= signature.size() && std::equal(signature.begin(), signature.end(), bytes.begin());
}

bool is_jpeg(const Bytes& bytes) { return starts_with(bytes, {0xFF, 0xD8, 0xFF}); }
bool is_png(const Bytes& bytes) { return starts_with(bytes, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'}); }

std::uint32_t big_endian(const Bytes& bytes, std::size_t at, int size) {
    std::uint32_t value = 0;
    for (int i = 0; i < size; ++i) value = value << 8 | bytes[at + i];
    return value;
}

// A JPEG is complete when its scan data is followed by the EOI marker FF D9. The segments before
// the first scan (SOS, FF DA) are skipped by their lengths, so that the EOI of an EXIF thumbnail
// does not count; inside scan data FF is only followed by 00 or a marker, so any FF D9 after
// the first scan is the end of the image (data appended after it, as in motion photos, is allowed).
bool jpeg_is_complete(const Bytes& bytes) {
    std::size_t at = 2;  // after SOI
    while (at + 4 <= bytes.size() && bytes[at] == 0xFF && bytes[at + 1] != 0xDA) {
        if (bytes[at + 1] == 0xFF) {  // fill byte before a marker
            ++at;
            continue;
        }
        at += 2 + big_endian(bytes, at + 2, 2);
    }
    for (; at + 1 < bytes.size(); ++at)
        if (bytes[at] == 0xFF && bytes[at + 1] == 0xD9) return true;
    return false;
}

// The width and height a PNG (its IHDR chunk) or a JPEG (its SOFn segment) declares, read before
// decoding; none for other formats or a header too short.
std::optional<std::uint64_t> declared_pixels(const Bytes& bytes) {
    if (is_png(bytes) && bytes.size() >= 24) return std::uint64_t{big_endian(bytes, 16, 4)} * big_endian(bytes, 20, 4);
    if (!is_jpeg(bytes)) return std::nullopt;
    for (std::size_t at = 2; at + 9 <= bytes.size() && bytes[at] == 0xFF;) {
        const unsigned char marker = bytes[at + 1];
        if (marker == 0xFF) {
            ++at;
            continue;
        }
        // SOF0 … SOF15, less DHT (C4), JPG (C8) and DAC (CC): precision, height, width.
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
            return std::uint64_t{big_endian(bytes, at + 5, 2)} * big_endian(bytes, at + 7, 2);
        at += 2 + big_endian(bytes, at + 2, 2);
    }
    return std::nullopt;
}

// A PNG is complete when its chunks (length, type, data, CRC) lead up to the IEND chunk.
bool png_is_complete(const Bytes& bytes) {
    constexpr std::size_t chunk_overhead = 12;
    for (std::size_t at = 8; at + chunk_overhead <= bytes.size(); at += chunk_overhead + big_endian(bytes, at, 4))
        if (std::memcmp(&bytes[at + 4], "IEND", 4) == 0) return true;
    return false;
}

}  // namespace

bool has_image_extension(const fs::path& path) {
    static const std::array<std::string, 21> extensions{".bmp", ".dib", ".jpeg", ".jpg", ".jpe", ".jp2", ".png",
                                                        ".webp", ".pbm", ".pgm", ".ppm", ".pxm", ".pnm", ".pfm",
                                                        ".sr",  ".ras", ".tiff", ".tif", ".exr", ".hdr", ".pic"};
    return std::ranges::find(extensions, lower_case(path.extension().string())) != extensions.end();
}

std::vector<fs::path> files_in(const fs::path& folder, const std::function<bool(const fs::path&)>& keep) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) throw Error(folder.string() + ": no such folder");
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, error))
        if (!entry.path().filename().string().starts_with('.') && entry.is_regular_file() && keep(entry.path()))
            files.push_back(entry.path());
    if (error) throw Error(folder.string() + ": cannot be listed: " + error.message());
    std::ranges::sort(files);
    return files;
}

void check_input_file(const fs::path& path) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (!fs::exists(status)) throw Error("no such file");
    if (!fs::is_regular_file(status)) throw Error("not a regular file");
    if (fs::file_size(path, error) == 0) throw Error("the file is empty (0 bytes)");
    if (!std::ifstream(path, std::ios::binary)) throw Error(std::string("cannot be read: ") + std::strerror(errno));
}

cv::Mat read_image(const fs::path& path) {
    // No pixel type saccade takes has more than 8 bytes (16-bit BGRA): a larger file holds a larger image.
    const std::uint64_t most = max_frame_pixels();
    if (fs::file_size(path) > 8 * most) throw Error("the file is larger than any image this machine can process");
    const Bytes bytes = read_bytes(path);
    if (const auto pixels = declared_pixels(bytes); pixels && *pixels > most)
        throw Error("the image declares " + std::to_string(*pixels) + " pixels; this machine can process at most " +
                    std::to_string(most) + " (its maps must fit in memory)");
    if ((is_jpeg(bytes) && !jpeg_is_complete(bytes)) || (is_png(bytes) && !png_is_complete(bytes)))
        throw Error("the image is truncated: its end marker is missing");
    cv::Mat image = cv::imdecode(bytes, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    if (image.empty()) throw Error("not an image that OpenCV can decode (corrupt, or another kind of file)");
    return image;
}

}  // namespace saccade::cli
