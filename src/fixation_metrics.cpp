// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/fixation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

namespace {

// MATLAB's eps, which the benchmark's KL code adds.
constexpr double epsilon = 2.220446049250313e-16;

using Values = std::span<const double>;

// A one-channel image as contiguous doubles of `size`, bilinearly resized where it is not of it.
cv::Mat as_double(const cv::Mat& image, cv::Size size, const char* what) {
    if (image.empty() || image.channels() != 1) throw Error(std::string(what) + " must be a non-empty one-channel image");
    cv::Mat out;
    image.convertTo(out, CV_64F);
    if (out.size() != size) cv::resize(out, out, size, 0, 0, cv::INTER_LINEAR);
    if (!cv::checkRange(out)) throw Error(std::string(what) + " holds NaN or infinite values");
    return out.isContinuous() ? out : out.clone();
}

Values values(const cv::Mat& m) { return {m.ptr<double>(), m.total()}; }

struct Moments {
    double mean = 0, deviation = 0;  // the population standard deviation
};

Moments moments(Values v) {
    double sum = 0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    double squares = 0;
    for (double x : v) squares += (x - mean) * (x - mean);
    return {mean, std::sqrt(squares / static_cast<double>(v.size()))};
}

double total(Values v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum;
}

// The pixel of an image of size `size` at a position relative to its extent.
cv::Point pixel_at(cv::Point2d relative, cv::Size size) {
    auto axis = [](double u, int n) { return static_cast<int>(std::clamp<long>(std::lround(u * n - 0.5), 0, n - 1)); };
    return {axis(relative.x, size.width), axis(relative.y, size.height)};
}

cv::Point2d relative_position(cv::Point p, cv::Size size) {
    return {(p.x + 0.5) / size.width, (p.y + 0.5) / size.height};
}

// A density on the grid of ShuffledNegatives, summing to 1.
cv::Mat density_on_grid(const cv::Mat& density, int grid) {
    cv::Mat d;
    density.convertTo(d, CV_64F);
    cv::resize(d, d, {grid, grid}, 0, 0, cv::INTER_AREA);
    return d / cv::sum(d)[0];
}

// The map's pixels in ascending order of value, kept per thread from image to image.
const std::vector<std::pair<float, int>>& ranking(Values map) {
    thread_local std::vector<std::pair<float, int>> order;
    order.resize(map.size());
    for (std::size_t i = 0; i < map.size(); ++i) order[i] = {static_cast<float>(map[i]), static_cast<int>(i)};
    std::ranges::sort(order);
    return order;
}

// The area under the ROC curve with each pixel a positive of weight P and a negative of weight
// Q, ties counted half: the Mann–Whitney statistic, exact. `order` sorts the map's values (as
// floats: a map's values closer than float precision count as a tie).
double weighted_auc(const std::vector<std::pair<float, int>>& order, Values P, Values Q) {
    double area = 0, negatives_below = 0, total_p = 0;
    for (std::size_t i = 0; i < order.size();) {
        double p = 0, q = 0;
        std::size_t j = i;
        for (; j < order.size() && order[j].first == order[i].first; ++j) {
            p += P[order[j].second];
            q += Q[order[j].second];
        }
        area += p * (negatives_below + 0.5 * q);
        negatives_below += q;
        total_p += p;
        i = j;
    }
    const double denominator = total_p * negatives_below;
    return denominator > 0 ? area / denominator : 0.5;
}

double auc_every_pixel_negative(const std::vector<std::pair<float, int>>& order, Values P) {
    thread_local std::vector<double> ones;
    ones.assign(P.size(), 1.0);
    return weighted_auc(order, P, ones);
}

double nss_of(Values map, Values P) {
    const Moments m = moments(map);
    if (!(m.deviation > 0)) return 0;
    double sum = 0;
    for (std::size_t i = 0; i < map.size(); ++i) sum += P[i] * (map[i] - m.mean);
    return sum / (m.deviation * total(P));
}

double cc_of(Values map, Values density) {
    const Moments a = moments(map), b = moments(density);
    if (!(a.deviation > 0 && b.deviation > 0)) return 0;
    double sum = 0;
    for (std::size_t i = 0; i < map.size(); ++i) sum += (map[i] - a.mean) * (density[i] - b.mean);
    return sum / (static_cast<double>(map.size()) * a.deviation * b.deviation);
}

// x·scale + offset of each value such that they sum to 1 (uniform where they sum to 0).
struct Affine {
    double scale, offset;
};
Affine to_distribution(Values v, double offset) {
    const double sum = total(v) + offset * static_cast<double>(v.size());
    return sum > 0 ? Affine{1.0 / sum, offset / sum} : Affine{0.0, 1.0 / static_cast<double>(v.size())};
}

double kl_of(Values map, Values density) {
    const double low = *std::ranges::min_element(map);
    const Affine p = to_distribution(map, low < 0 ? -low : 0.0);  // a map with negative values starts at 0
    const Affine q = to_distribution(density, 0.0);
    double sum = 0;
    for (std::size_t i = 0; i < map.size(); ++i) {
        const double qi = density[i] * q.scale + q.offset, pi = map[i] * p.scale + p.offset;
        sum += qi * std::log(epsilon + qi / (pi + epsilon));
    }
    return sum;
}

// Scaled to [0, 1] (unless constant), then to sum 1.
Affine min_max_distribution(Values v) {
    // (x − lo)/(hi − lo) made to sum 1 is (x − lo)/Σ(x − lo): the range cancels.
    const auto [lo, hi] = std::ranges::minmax(v);
    return to_distribution(v, hi > lo ? -lo : 0.0);
}

double sim_of(Values map, Values density) {
    const Affine p = min_max_distribution(map), q = min_max_distribution(density);
    double sum = 0;
    for (std::size_t i = 0; i < map.size(); ++i) sum += std::min(map[i] * p.scale + p.offset, density[i] * q.scale + q.offset);
    return sum;
}

void check_negatives(const cv::Mat& negatives, cv::Size size) {
    if (negatives.size() != size || negatives.type() != CV_64F || !negatives.isContinuous())
        throw Error("shuffled AUC: the negatives are not a continuous CV_64F map of the image's size");
}

}  // namespace

cv::Mat Fixations::positives() const {
    if (points.empty()) return as_double(density, size, "the fixation density");
    cv::Mat counts(size, CV_64F, cv::Scalar(0));
    for (const cv::Point& p : points) counts.at<double>(p) += 1;
    return counts;
}

void validate(const Fixations& f) {
    if (f.size.width <= 0 || f.size.height <= 0) throw Error("the fixations' image size must be positive");
    if (f.points.empty() && f.density.empty()) throw Error("no fixation: neither points nor a density");
    const cv::Rect image({0, 0}, f.size);
    for (const cv::Point& p : f.points)
        if (!image.contains(p))
            throw Error("the fixation (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") lies outside the " +
                        std::to_string(f.size.width) + "×" + std::to_string(f.size.height) + " image");
    if (f.density.empty()) return;
    if (f.density.size() != f.size) throw Error("the fixation density is not of the image's size");
    const cv::Mat d = as_double(f.density, f.size, "the fixation density");
    if (*std::ranges::min_element(values(d)) < 0) throw Error("the fixation density holds negative values");
    if (!(total(values(d)) > 0)) throw Error("the fixation density is zero everywhere");
}

ShuffledNegatives::ShuffledNegatives(const std::vector<Fixations>& images, int grid)
    : images_(static_cast<int>(images.size())), grid_(grid) {
    if (grid < 1) throw Error("shuffled AUC: the grid must have at least one cell");
    for (const Fixations& f : images) {
        validate(f);
        if (f.points.empty()) {
            const cv::Mat d = density_on_grid(f.density, grid);
            if (densities_.empty()) densities_ = d;
            else densities_ += d;
        }
        const double weight = 1.0 / static_cast<double>(f.points.size());
        for (const cv::Point& p : f.points) points_.push_back({relative_position(p, f.size), weight});
    }
}

cv::Mat ShuffledNegatives::of(const Fixations& image) const {
    if (images_ < 2) return {};
    cv::Mat negatives(image.size, CV_64F, cv::Scalar(0));
    if (!densities_.empty()) {
        const cv::Mat others = image.points.empty() ? cv::Mat(densities_ - density_on_grid(image.density, grid_)) : densities_;
        cv::resize(others, negatives, image.size, 0, 0, cv::INTER_LINEAR);
    }
    for (const Point& p : points_) negatives.at<double>(pixel_at(p.at, image.size)) += p.weight;
    // The image's own points taken back out: they land on the pixels they came from.
    for (const cv::Point& p : image.points) negatives.at<double>(p) -= 1.0 / static_cast<double>(image.points.size());
    return cv::max(negatives, 0.0);  // rounding can leave −1e-17 where the image alone had weight
}

double auc_judd(const cv::Mat& map, const Fixations& f) {
    const cv::Mat m = as_double(map, f.size, "the saliency map"), P = f.positives();
    return auc_every_pixel_negative(ranking(values(m)), values(P));
}

double shuffled_auc(const cv::Mat& map, const Fixations& f, const cv::Mat& negatives) {
    check_negatives(negatives, f.size);
    const cv::Mat m = as_double(map, f.size, "the saliency map"), P = f.positives();
    return weighted_auc(ranking(values(m)), values(P), values(negatives));
}

double nss(const cv::Mat& map, const Fixations& f) {
    return nss_of(values(as_double(map, f.size, "the saliency map")), values(f.positives()));
}

double cc(const cv::Mat& map, const cv::Mat& density) {
    const cv::Mat d = as_double(density, density.size(), "the fixation density");
    return cc_of(values(as_double(map, d.size(), "the saliency map")), values(d));
}

double kl(const cv::Mat& map, const cv::Mat& density) {
    const cv::Mat d = as_double(density, density.size(), "the fixation density");
    return kl_of(values(as_double(map, d.size(), "the saliency map")), values(d));
}

double sim(const cv::Mat& map, const cv::Mat& density) {
    const cv::Mat d = as_double(density, density.size(), "the fixation density");
    return sim_of(values(as_double(map, d.size(), "the saliency map")), values(d));
}

Scores score(const cv::Mat& map, const Fixations& f, const cv::Mat& negatives) {
    validate(f);
    const cv::Mat m = as_double(map, f.size, "the saliency map"), P = f.positives();
    const auto& order = ranking(values(m));
    Scores s;
    s.auc_judd = auc_every_pixel_negative(order, values(P));
    if (!negatives.empty()) {
        check_negatives(negatives, f.size);
        s.shuffled_auc = weighted_auc(order, values(P), values(negatives));
    }
    s.nss = nss_of(values(m), values(P));
    if (!f.density.empty()) {
        const cv::Mat d = as_double(f.density, f.size, "the fixation density");
        s.cc = cc_of(values(m), values(d));
        s.kl = kl_of(values(m), values(d));
        s.sim = sim_of(values(m), values(d));
    }
    return s;
}

}  // namespace saccade
