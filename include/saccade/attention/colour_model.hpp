// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A searched object's model for the goncalves model's top-down search (Gonçalves, Sec. 6: "the
// system computes the likelihood that an object model appears in each position of the image in a
// coarse level"): its colours, located by histogram backprojection (Swain & Ballard, "Color
// indexing", IJCV 7(1), 1991). The fovea's features are intensity only; the likelihood reaches
// them as the low-level weights W of FoveaInputs.
#include <opencv2/core.hpp>

namespace saccade {

class ColourModel {
public:
    // The histogram of the object's pixels, `object` of the BGR8 image `view`, over Swain and
    // Ballard's opponent axes: wb = b + g + r in 8 bins, rg = r − g and by = 2b − r − g in 16 each.
    // Throws saccade::Error for an image that is not BGR8 or a box with no pixel in it.
    ColourModel(const cv::Mat& view, const cv::Rect& object);

    // Per region of level 0 (size × size over the whole BGR8 frame, the regions of the fovea), the
    // likelihood that the object appears there, in [0, 1]: the mean over the region's pixels of
    // the ratio histogram min(object / frame, 1) of pixel counts, the share of the frame's pixels
    // of each colour that one object of the example's size could account for: 1 where the frame
    // has no more of the colour than the example's box had (a larger or second instance scores
    // less, in proportion); colours common in the frame score little, however much the object
    // has of them. Throws saccade::Error for a frame that is not BGR8 or smaller than size × size.
    cv::Mat likelihood(const cv::Mat& frame, int size) const;

private:
    cv::Mat histogram_;  // CV_32F, 8 × 16 × 16 pixel counts
};

}  // namespace saccade
