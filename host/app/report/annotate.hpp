// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Pictures of what the host did: the annotated video frame, the timeline of the paper's Fig. 8,
// a contact sheet of representative frames as in its Figs. 6–7.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/attention/frame_record.hpp"

namespace saccade {

// The state marker of the paper's Fig. 6: rectangle BU_s, diamond TD_s, circle TD_o, star BU_e.
void draw_state_marker(cv::Mat& image, State state, cv::Point centre, int size, const cv::Scalar& colour);

// The frame as the video shows it: outside the FOA dimmed (the FOA as a masked region), the
// state marker at the FOA's centre, the detections boxed, state and uncertainty as text.
void annotate(cv::Mat& frame, const FrameRecord& record);

// Uncertainty in bits over the frames with the threshold line, the operating intervals
// (TD_o) shaded, a band of the state under it and the transitions marked.
cv::Mat plot_timeline(const std::vector<FrameRecord>& records, double threshold_bits, cv::Size size = {1200, 420});

// Frames side by side in rows of `columns`, each with its caption underneath.
cv::Mat contact_sheet(const std::vector<cv::Mat>& frames, const std::vector<std::string>& captions, int columns = 3,
                      int tile_width = 320);

}  // namespace saccade
