// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The files a run writes as it goes, shared by `saccade run` and both demos: a JSON-lines
// timeline flushed line by line, and the annotated video opened at its first frame.
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace saccade::cli {

// Creates the folder (and its parents) and gives it back; throws saccade::Error naming it when it
// cannot.
std::filesystem::path make_output_folder(const std::filesystem::path& folder);

// Write `file` (a picture; JSON indented by 2) or throw saccade::Error naming it.
void write_picture(const std::filesystem::path& file, const cv::Mat& image);
void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& json);

// Runs `frames` and then `finish`, also when `frames` throws: what was written is then complete
// and readable, and the error goes on.
template <class Frames, class Finish>
void run_then_finish(Frames frames, Finish finish) {
    try {
        frames();
    } catch (...) {
        finish();
        throw;
    }
    finish();
}

// FOLDER/NAME, one JSON object a line, each flushed: a run that is killed still leaves every
// finished line.
class JsonLines {
public:
    JsonLines(const std::filesystem::path& folder, const std::string& name);  // throws saccade::Error
    void add(const nlohmann::ordered_json& line);
    void close() { file_.close(); }

private:
    std::filesystem::path path_;
    std::ofstream file_;
};

// FOLDER/annotated.mp4 where the OpenCV build writes MP4, else annotated.avi (Motion-JPEG, which
// every build writes), opened at the first frame with its size.
class AnnotatedVideo {
public:
    AnnotatedVideo(std::filesystem::path folder, double fps);
    void write(const cv::Mat& frame);  // throws saccade::Error when the video cannot be written
    void release() { video_.release(); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path folder_;
    double fps_;
    cv::VideoWriter video_;
    std::filesystem::path path_;
};

}  // namespace saccade::cli
