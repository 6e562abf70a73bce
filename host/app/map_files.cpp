// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/map_files.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/input_file.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::pair<const char*, MapFormat>, 3> format_names{
    {{"tiff", MapFormat::tiff}, {"png", MapFormat::png}, {"npy", MapFormat::npy}}};

// NumPy's format 1.0: magic, version, a little-endian 16-bit header length, then a Python dict
// literal padded with spaces to a multiple of 64 bytes and ended by '\n'.
constexpr char npy_magic[] = "\x93NUMPY";

void write_npy(const fs::path& file, const cv::Mat& map) {
    cv::Mat data;
    map.convertTo(data, CV_32F);
    if (!data.isContinuous()) data = data.clone();
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(data.rows) + ", " +
                         std::to_string(data.cols) + "), }";
    const std::size_t unpadded = 6 + 2 + 2 + header.size() + 1;
    header.append((64 - unpadded % 64) % 64, ' ');
    header += '\n';
    std::ofstream out(file, std::ios::binary);
    const auto length = static_cast<std::uint16_t>(header.size());
    const char preamble[10] = {npy_magic[0], npy_magic[1], npy_magic[2], npy_magic[3], npy_magic[4], npy_magic[5], 1, 0,
                               static_cast<char>(length & 0xff), static_cast<char>(length >> 8)};
    out.write(preamble, sizeof preamble);
    out << header;
    out.write(reinterpret_cast<const char*>(data.data), static_cast<std::streamsize>(data.total() * sizeof(float)));
    if (!out) throw Error("cannot write " + file.string());
}

// The .npy types a saliency map comes in: little-endian floats and unsigned integers.
int npy_type(const std::string& descr) {
    static const std::array<std::pair<const char*, int>, 6> types{
        {{"<f4", CV_32F}, {"<f8", CV_64F}, {"|u1", CV_8U}, {"<u1", CV_8U}, {"<u2", CV_16U}, {"|b1", CV_8U}}};
    for (const auto& [name, type] : types)
        if (descr == name) return type;
    throw Error("a .npy array of type '" + descr + "': float32, float64, uint8 or uint16 (little-endian) expected");
}

cv::Mat read_npy(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    if (bytes.size() < 10 || std::memcmp(bytes.data(), npy_magic, 6) != 0) throw Error("not a NumPy .npy file (no magic)");
    const int major = bytes[6];
    const std::size_t length_bytes = major == 1 ? 2 : 4;
    std::size_t header_length = 0;
    for (std::size_t i = 0; i < length_bytes; ++i)
        header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    const std::size_t data_at = 8 + length_bytes + header_length;
    if (data_at > bytes.size()) throw Error("a truncated .npy header");
    const std::string header(bytes.begin() + static_cast<long>(8 + length_bytes), bytes.begin() + static_cast<long>(data_at));
    std::smatch descr, order, shape;
    if (!std::regex_search(header, descr, std::regex("'descr':\\s*'([^']+)'")) ||
        !std::regex_search(header, order, std::regex("'fortran_order':\\s*(True|False)")) ||
        !std::regex_search(header, shape, std::regex("'shape':\\s*\\((\\d+),\\s*(\\d+),?\\s*\\)")))
        throw Error("a .npy header without a 2-D shape, a type and an order: " + header);
    const int type = npy_type(descr[1]);
    const long rows = std::stol(shape[1]), cols = std::stol(shape[2]);
    if (rows <= 0 || cols <= 0 || rows > 1 << 16 || cols > 1 << 16) throw Error("a .npy array of shape (" + shape[1].str() + ", " + shape[2].str() + ")");
    cv::Mat map(static_cast<int>(rows), static_cast<int>(cols), type);
    const std::size_t size = map.total() * map.elemSize();
    if (bytes.size() - data_at < size) throw Error("the .npy file is truncated: its data is shorter than its shape");
    std::memcpy(map.data, bytes.data() + data_at, size);
    return order[1] == "True" ? cv::Mat(map.reshape(1, static_cast<int>(cols)).t()) : map;
}

}  // namespace

MapFormat parse_map_format(const std::string& name) {
    for (const auto& [text, format] : format_names)
        if (name == text) return format;
    throw Error("unknown map format '" + name + "': tiff, png or npy expected");
}

std::string extension(MapFormat format) {
    for (const auto& [text, f] : format_names)
        if (f == format) return std::string(".") + text;
    return {};
}

void write_map(const fs::path& file, const cv::Mat& map, MapFormat format) {
    switch (format) {
    case MapFormat::npy: write_npy(file, map); return;
    case MapFormat::png: {
        double peak = 0;
        cv::minMaxLoc(map, nullptr, &peak);
        cv::Mat grey;
        map.convertTo(grey, CV_8U, peak > 0 ? 255.0 / peak : 0.0);  // scaled to the map's maximum
        if (!cv::imwrite(file.string(), grey)) throw Error("cannot write " + file.string());
        return;
    }
    case MapFormat::tiff: {
        cv::Mat values;
        map.convertTo(values, CV_32F);
        if (!cv::imwrite(file.string(), values)) throw Error("cannot write " + file.string());
        return;
    }
    }
}

bool has_map_extension(const fs::path& file) {
    std::string ext = file.extension().string();
    std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext == ".npy" || has_image_extension(file);
}

cv::Mat read_map(const fs::path& file) {
    check_input_file(file);
    std::string ext = file.extension().string();
    std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return std::tolower(c); });
    cv::Mat map;
    if (ext == ".npy") {
        map = read_npy(file);
    } else {
        map = read_image(file);
        if (map.channels() == 4) cv::cvtColor(map, map, cv::COLOR_BGRA2GRAY);
        else if (map.channels() == 3) cv::cvtColor(map, map, cv::COLOR_BGR2GRAY);
        else if (map.channels() != 1) throw Error("a map with " + std::to_string(map.channels()) + " channels");
    }
    cv::Mat values;
    map.convertTo(values, CV_32F);
    if (!cv::checkRange(values)) throw Error("the map holds NaN or infinite values");
    return values;
}

}  // namespace saccade::cli
