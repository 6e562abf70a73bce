// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Embedding saccade: the saliency and surprise maps of a video and where to look in each frame.
#include <iostream>

#include <opencv2/videoio.hpp>
#include <saccade/saccade.hpp>

int main(int argc, char** argv) try {
    if (argc != 2) {
        std::cerr << "usage: embed VIDEO\n";
        return 2;
    }
    cv::VideoCapture video(argv[1]);
    if (!video.isOpened()) throw saccade::Error(std::string("cannot open ") + argv[1]);
    const saccade::Config config;  // or saccade::load_config("attention.yaml")
    saccade::Pipeline pipeline(config, saccade::Backend::cpu);
    cv::Mat frame;
    for (int i = 0; i < 5 && video.read(frame); ++i) {
        const saccade::Maps& maps = pipeline.process(frame);
        const auto fixations = saccade::attend(maps, maps.saliency, 3, config.fixations);
        double peak_bits = 0;
        cv::minMaxLoc(maps.surprise, nullptr, &peak_bits);
        std::cout << "frame " << maps.frame_index << ": look at " << fixations.front().position
                  << ", surprise peak " << peak_bits << " bit\n";
    }
    return 0;
} catch (const saccade::Error& e) {
    std::cerr << "embed: " << e.what() << '\n';
    return 2;
}
