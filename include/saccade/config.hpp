#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace saccade {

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
};

struct GaborConfig {
    int orientations = 4;     // θ_i = i · 180° / orientations
    int size = 9;             // kernel side in pixels of the pyramid level (odd)
    float sigma = 2.0f;       // Gaussian envelope, pixels
    float wavelength = 6.0f;  // carrier period, pixels
};

struct NormalizeConfig {
    float M = 1.0f;                     // N(·) scales every map to [0, M]
    float local_max_threshold = 0.1f;   // local maxima below this fraction of M are not counted in m̄
    float flat_range = 1e-5f;           // a map whose max − min is below this is flat: N(·) gives 0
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
    SurpriseMemory memory = SurpriseMemory::paper;
};

struct FixationsConfig {
    // Inhibition of return for winner-take-all: a disk of this fraction of min(width, height)
    // of the input around each attended location (Itti et al.: one sixth).
    float ior_radius = 1.0f / 6.0f;
};

struct Config {
    ChannelsConfig channels;
    FeatureMapsConfig feature_maps;
    GaborConfig gabor;
    NormalizeConfig normalize;
    WeightsConfig weights;
    SurpriseConfig surprise;
    FixationsConfig fixations;

    // Pyramid levels 0 … levels()-1 needed by the center–surround scales.
    int levels() const;
    // The smallest frame the pyramid accepts: 2^(levels()-1) on each side.
    int min_frame_side() const;
};

// Checks every value; throws saccade::Error naming the key and its allowed range.
void validate(const Config& config);
// Parses YAML text (keys as above; absent keys keep their defaults) and validates the result.
// `where` names the source in error messages. surprise.B defaults to 1/(1−ξ) of the given ξ.
Config parse_config(const std::string& yaml, const std::string& where = "config");
Config load_config(const std::filesystem::path& path);

std::string to_string(SurpriseFormula formula);
std::string to_string(SurpriseMemory memory);

}  // namespace saccade
