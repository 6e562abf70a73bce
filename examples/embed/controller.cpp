// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Embedding the attention controller: where a robot should look in each frame of a video, and
// the task's state as the main paper's Fig. 2 switches it, for one target found by a cascade.
#include <iostream>
#include <memory>

#include <opencv2/videoio.hpp>
#include <saccade/attention/attention_controller.hpp>
#include <saccade/attention/cascade_detector.hpp>
#include <saccade/saccade.hpp>

int main(int argc, char** argv) try {
    if (argc != 3) {
        std::cerr << "usage: embed_controller VIDEO CASCADE.xml\n";
        return 2;
    }
    cv::VideoCapture video(argv[1]);
    if (!video.isOpened()) throw saccade::Error(std::string("cannot open ") + argv[1]);
    auto detector = std::make_shared<saccade::CascadeDetector>(saccade::CascadeDetectorConfig{.cascade = argv[2]});
    saccade::AttentionController controller(saccade::HostConfig{}, {{"person", detector, 0}},
                                            saccade::Pipeline(saccade::Config{}, saccade::Backend::cpu));
    cv::Mat frame;
    for (int i = 0; i < 5 && video.read(frame); ++i) {
        const saccade::Decision d = controller.step(frame);
        std::cout << "frame " << d.frame << ": " << saccade::to_string(d.state) << ", look at "
                  << (d.foa ? *d.foa : cv::Rect()) << (d.detection ? ", target found" : "");
        for (const saccade::TransitionEvent& e : d.transitions) std::cout << ", " << saccade::to_string(e.name);
        std::cout << '\n';
    }
    return 0;
} catch (const saccade::Error& e) {
    std::cerr << "embed_controller: " << e.what() << '\n';
    return 2;
}
