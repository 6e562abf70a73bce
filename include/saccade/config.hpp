// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// One plain struct tree; every default follows Itti, Koch & Niebur (1998) or the main paper
// (Xu, Kühnlenz, Buss) unless docs/configuration.md gives the reason for another choice.
// The YAML keys are the field names: `feature_maps.centers`, `surprise.xi`, ...

struct ChannelsConfig {
    // r, g, b are normalised by I only where I > intensity_threshold * max(I), else set to 0
    // (Itti et al.: hue is not perceivable at low luminance).
    float intensity_threshold = 0.1f;
};

struct FeatureMapsConfig {
    std::vector<int> centers{2, 3, 4};  // c: center levels
    std::vector<int> deltas{3, 4};      // δ: surround s = c + δ
    int map_level = 4;                  // level of the conspicuity and saliency maps
    // The scales above are for frames of at least 2^(levels()−1) pixels a side (256 with the
    // defaults). With adapt, a smaller frame takes the centres and the map level an octave lower
    // for each halving of its shorter side, as long as they stay ≥ 0 (64 pixels with the
    // defaults); without, a smaller frame is refused. A file that sets centers, deltas or
    // map_level and not adapt turns it off: the scales it names are then the ones used.
    bool adapt = true;
};

struct GaborConfig {
    int orientations = 4;     // θ_i = i · 180° / orientations
    int size = 9;             // kernel side in pixels of the pyramid level (odd)
    float sigma = 2.0f;       // Gaussian envelope, pixels
    float wavelength = 6.0f;  // carrier period, pixels
};

// N(·): Itti, Koch & Niebur's (1998) weighting by the local maxima, or the iterative within-map
// competition of Itti & Koch (2001, J. Electronic Imaging 10(1)) as the iLab Neuromorphic Vision
// Toolkit implements it.
enum class NormalizeMethod { maxima, iterative };

struct NormalizeConfig {
    NormalizeMethod method = NormalizeMethod::maxima;
    float ceiling = 1.0f;               // N(·) scales every map to [0, ceiling] (Itti's M)
    float local_max_threshold = 0.1f;   // maxima: local maxima below this fraction of M are not counted in m̄
    float flat_range = 1e-5f;           // a map whose max − min is below this is flat: N(·) gives 0
    // iterative: M ← |M + M ∗ DoG − C_inh·max(M)|≥0, `iterations` times, with the difference of
    // Gaussians c_ex²·G(σ_ex) − c_inh²·G(σ_inh), σ as fractions of the map's longer side.
    int iterations = 5;
    float sigma_ex = 0.02f, sigma_inh = 0.25f;
    float c_ex = 0.5f, c_inh = 1.5f;
    float C_inh = 0.02f;
};

struct SaliencyConfig {
    // σ of a Gaussian blur of S, as a fraction of the map's width: the map is compared with
    // human fixations at the resolution they have (docs/configuration.md). 0: none.
    float blur = 0.03f;
};

struct WeightsConfig {  // w_f of S = Σ w_f N(F̄) / Σ w_f: the top-down bias input
    float intensity = 1.0f;
    float color = 1.0f;
    float orientation = 1.0f;
};

enum class SurpriseFormula { exact, as_printed };
enum class SurpriseMemory { paper, accumulate };

struct SurpriseConfig {
    float A = 1.0f;                 // initial shape α
    float xi = 0.7f;                // forgetting factor ξ ∈ (0, 1)
    float B = 1.0f / (1.0f - 0.7f); // initial inverse scale β; default the fixed point 1/(1−ξ)
    SurpriseFormula formula = SurpriseFormula::exact;
    SurpriseMemory memory = SurpriseMemory::accumulate;
};

struct FixationsConfig {
    // Inhibition of return for winner-take-all: a disk of this fraction of min(width, height)
    // of the input around each attended location (Itti et al.: one sixth).
    float ior_radius = 1.0f / 6.0f;
};

// The bottom-up model: Itti, Koch & Niebur's saliency with the main paper's surprise (the
// default; saccade::Pipeline), or Gonçalves' multi-resolution fovea with task-weighted saliency
// (saccade::FoveaPipeline).
enum class Model { itti, goncalves };

// The weights w of Gonçalves' eq. 7, S = w_D·D + w_I0·I^(0) + w_I1·I^(1) + w_I2·I^(2) + w_M·M
// + w_E·E + w_P·P + w_T·T + w_H·H, one per attentional feature map.
struct TaskWeights {
    float D = 0, I0 = 0, I1 = 0, I2 = 0, M = 0, E = 0, P = 0, T = 0, H = 0;
};
// Each weight's name (its key in the configuration and in saved policies) and member.
inline constexpr std::array<std::pair<std::string_view, float TaskWeights::*>, 9> task_weight_names{{
    {"D", &TaskWeights::D}, {"I0", &TaskWeights::I0}, {"I1", &TaskWeights::I1}, {"I2", &TaskWeights::I2}, {"M", &TaskWeights::M},
    {"E", &TaskWeights::E}, {"P", &TaskWeights::P}, {"T", &TaskWeights::T}, {"H", &TaskWeights::H}}};

// The task profiles of the paper's Fig. 5. The OCR text of the table lost most of it; the
// defaults and which of them are readings or choices are in docs/configuration.md.
enum class Profile { monitor, search, reach, avoid };
inline constexpr std::array<Profile, 4> all_profiles{Profile::monitor, Profile::search, Profile::reach, Profile::avoid};

struct Profiles {
    TaskWeights monitor{1, 1, 1, 1, 1, 3, 0, 1, 0};
    TaskWeights search{1, 1, 1, 1, 1, 0, 0, 3, 0};
    TaskWeights reach{1, 1, 1, 1, 1, 3, 3, 0, 3};
    TaskWeights avoid{3, 1, 1, 1, 3, 0, 1, 0, 1};
    const TaskWeights& operator[](Profile profile) const;
    TaskWeights& operator[](Profile profile);
};

struct GoncalvesConfig {
    int levels = 4;      // fovea levels: 0 covers the whole image, levels−1 is an unsampled size × size window
    int size = 16;       // every level is size × size cells
    float sigma = 1.0f;  // σ of the Gaussian-derivative kernels, in cells; radius ceil(4σ)
    // Stereo disparity D (cascade correlation of I^(2), docs/model-goncalves.md): the largest
    // disparity sought, in cells of level 0 (the same pixels on every level), and the radius of
    // the compared patch, in cells of a level.
    int disparity_range = 2;
    int disparity_patch = 1;
    Profile profile = Profile::monitor;  // the task profile that FoveaPipeline weights S with by default
    Profiles profiles;

    int radius() const;  // of the Gaussian-derivative kernels: ceil(4σ)
};

struct Config {
    Model model = Model::itti;
    GoncalvesConfig goncalves;
    ChannelsConfig channels;
    FeatureMapsConfig feature_maps;
    GaborConfig gabor;
    NormalizeConfig normalize;
    SaliencyConfig saliency;
    WeightsConfig weights;
    SurpriseConfig surprise;
    FixationsConfig fixations;

    // Pyramid levels 0 … levels()-1 needed by the center–surround scales.
    int levels() const;
    // The smallest frame the model accepts on each side: 2^(levels()-1) for the Itti pyramid,
    // less the octaves feature_maps.adapt may go down; goncalves.size for the fovea.
    int min_frame_side() const;
    // The configuration a frame of this size runs with: feature_maps as given, or with adapt the
    // centres and the map level the octaves lower that the frame needs (adapt then false).
    // Throws saccade::Error, naming the keys to change, for a frame smaller than min_frame_side().
    Config for_frame(int width, int height) const;
};

// Checks every value; throws saccade::Error naming the key and its allowed range.
void validate(const Config& config);
// Parses YAML text (keys as above; absent keys keep their defaults) and validates the result.
// `where` names the source in error messages. surprise.B defaults to 1/(1−ξ) of the given ξ.
Config parse_config(const std::string& yaml, const std::string& where = "config");
Config load_config(const std::filesystem::path& path);

// A task profile of the goncalves model as the Itti model's top-down bias: w_I = w_I0 (order 0
// is the smoothed intensity), w_O = (w_I1 + w_I2)/2 (the first and second derivatives are the
// edges and bars that Itti's Gabor maps see as orientation), w_C = base.color (the fovea has no
// colour feature). M, E, P, T, H have no Itti counterpart.
WeightsConfig itti_weights(const TaskWeights& task, const WeightsConfig& base);

std::string to_string(Model model);
std::string to_string(Profile profile);
Profile parse_profile(const std::string& name);  // "monitor", "search", "reach", "avoid"
std::string to_string(NormalizeMethod method);
std::string to_string(SurpriseFormula formula);
std::string to_string(SurpriseMemory memory);

}  // namespace saccade
