// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/output_files.hpp"

#include <opencv2/imgcodecs.hpp>

#include "app/cli_support.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

fs::path make_output_folder(const fs::path& folder) {
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw Error("cannot create the output folder " + folder.string() + ": " + error.message());
    return folder;
}

void write_picture(const fs::path& file, const cv::Mat& image) {
    if (!cv::imwrite(file.string(), image)) throw Error("cannot write " + file.string());
}

void write_json(const fs::path& file, const nlohmann::ordered_json& json) {
    std::ofstream out(file);
    out << json.dump(2) << '\n';
    if (!out) throw Error("cannot write " + file.string());
}

JsonLines::JsonLines(const fs::path& folder, const std::string& name) : path_(output_path(folder, name)), file_(path_) {
    if (!file_) throw Error("cannot write " + path_.string());
}

void JsonLines::add(const nlohmann::ordered_json& line) {
    file_ << line.dump() << '\n';
    file_.flush();
    if (!file_) throw Error("cannot write " + path_.string());
}

AnnotatedVideo::AnnotatedVideo(fs::path folder, double fps) : folder_(std::move(folder)), fps_(fps > 0 ? fps : 25.0) {}

void AnnotatedVideo::write(const cv::Mat& frame) {
    if (!video_.isOpened()) {
        path_ = output_path(folder_, "annotated.mp4");
        if (!video_.open(path_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, frame.size())) {
            path_ = output_path(folder_, "annotated.avi");
            if (!video_.open(path_.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, frame.size()))
                throw Error("cannot write the annotated video " + path_.string());
        }
    }
    video_.write(frame);
}

}  // namespace saccade::cli
