// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/fovea_run_session.hpp"

#include <chrono>

#include "app/fovea_run_outputs.hpp"
#include "app/run_session.hpp"
#include "saccade/attention/fovea_attention.hpp"
#include "saccade/error.hpp"
#include "saccade/fovea_pipeline.hpp"

namespace saccade::cli {

void run_fovea(const RunOptions& options, FrameSource source, const Config& config) {
    if (!options.task.empty())
        throw Error("run: --task " + options.task + ": a task file's targets are the Itti model's attention controller's; model "
                    "goncalves runs the fovea with the profile goncalves.profile (leave --task out)");
    FoveaPipeline pipeline(config, options.backend.parsed(), options.backend.pipeline_options());
    FoveaAttention attention(config.goncalves);
    const Profile behaviour = config.goncalves.profile;
    const TaskWeights weights = config.goncalves.profiles[behaviour];
    FoveaRunOutputs outputs(options.out, 25.0, {{"model", "goncalves"}, {"behaviour", to_string(behaviour)}, {"input", options.input}});
    NoticeLine notice;
    notice.show(pipeline.notice());
    outputs.record([&] {
        for_each_frame(options, source, [&](long i, const cv::Mat& frame, double decode_ms) {
            const auto start = std::chrono::steady_clock::now();
            const FoveaMaps& maps = pipeline.process(frame, attention.inputs(weights));
            notice.show(pipeline.notice());
            FoveaFrameRecord record{.frame = i, .behaviour = behaviour, .fovea_centre = maps.centre, .weights = weights,
                                    .fixation = attention.attend(maps)};
            record.ms["decode"] = decode_ms;
            record.ms["fovea"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            outputs.add(record, maps.windows, frame);
            return "level " + std::to_string(record.fixation->level);
        });
    });
}

}  // namespace saccade::cli
