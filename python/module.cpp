// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// saccade._saccade: the library's pipelines on numpy arrays (python/saccade/__init__.py wraps it).
// Frames come in as numpy arrays viewed as cv::Mat without a copy where they are C-contiguous
// uint8 or uint16; maps go out as float32 arrays copied from the pipeline's buffers, which the next
// frame overwrites. The GIL is released while a frame is processed.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/report/frame_json.hpp"
#include "app/selftest_results.hpp"
#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/frame_record.hpp"
#include "saccade/attention/task_file.hpp"
#include "saccade/saccade.hpp"
#include "saliency_batch.hpp"

namespace py = pybind11;

namespace saccade {
namespace {

// A frame: H×W grey, H×W×3 BGR or H×W×4 BGRA, uint8 or uint16. Another dtype or shape is a
// TypeError or ValueError naming what came; a non-contiguous array is copied to a contiguous one
// (`keep` holds that copy while the frame is used).
cv::Mat as_frame(const py::array& image, py::array& keep, const char* what) {
    const bool bytes = image.dtype().is(py::dtype::of<std::uint8_t>());
    const bool words = image.dtype().is(py::dtype::of<std::uint16_t>());
    if (!bytes && !words)
        throw py::type_error(std::string(what) + ": a uint8 or uint16 array expected, got dtype " +
                             py::str(image.dtype()).cast<std::string>());
    const auto rank = image.ndim();
    const py::ssize_t channels = rank == 3 ? image.shape(2) : 1;
    if (!(rank == 2 || (rank == 3 && (channels == 1 || channels == 3 || channels == 4))))
        throw py::value_error(std::string(what) + ": an H×W, H×W×3 (BGR) or H×W×4 (BGRA) array expected, got " +
                              std::to_string(rank) + " dimensions" + (rank == 3 ? " with " + std::to_string(channels) + " channels" : ""));
    if (bytes)
        keep = py::array_t<std::uint8_t, py::array::c_style>::ensure(image);
    else
        keep = py::array_t<std::uint16_t, py::array::c_style>::ensure(image);
    const int type = CV_MAKETYPE(bytes ? CV_8U : CV_16U, static_cast<int>(channels));
    return cv::Mat(static_cast<int>(keep.shape(0)), static_cast<int>(keep.shape(1)), type, keep.mutable_data());
}

// A copy of a CV_32F map as a float32 array (empty maps give a 0×0 array).
py::array_t<float> to_array(const cv::Mat& map) {
    py::array_t<float> out({map.rows, map.cols});
    for (int y = 0; y < map.rows; ++y) std::memcpy(out.mutable_data(y), map.ptr<float>(y), sizeof(float) * static_cast<std::size_t>(map.cols));
    return out;
}

// A float32 H×W region map of the fovea inputs as a CV_32F header on the array, which the caller
// holds while the frame is processed.
cv::Mat as_region_map(const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& map) {
    if (!map) return {};
    if (map->ndim() != 2) throw py::value_error("fovea region maps are 2-D arrays");
    return cv::Mat(static_cast<int>(map->shape(0)), static_cast<int>(map->shape(1)), CV_32F, const_cast<float*>(map->data()));
}

py::dict pass_times_of(const std::vector<PassTime>& times) {
    py::dict out;
    for (const PassTime& t : times) out[py::str(t.pass)] = t.ms;
    return out;
}

Config make_config(const py::object& source) {
    if (source.is_none()) return Config{};
    if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__"))
        return load_config(py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>());
    if (py::isinstance<py::dict>(source))  // JSON is YAML: the reader's checks and messages apply
        return parse_config(py::module_::import("json").attr("dumps")(source).cast<std::string>(), "config");
    throw py::type_error("config: None, a dict or a path to a YAML file expected");
}

py::dict describe(const Maps& maps) {
    py::dict out;
    out["saliency"] = to_array(maps.saliency);
    out["surprise"] = to_array(maps.surprise);
    py::dict conspicuity;
    for (int f = 0; f < feature_count; ++f) conspicuity[py::str(to_string(Feature(f)))] = to_array(maps.conspicuity[f]);
    out["conspicuity"] = conspicuity;
    py::list features;
    for (const FeatureMap& m : maps.features) {
        py::dict feature;
        feature["name"] = m.name;
        feature["center"] = m.center;
        feature["surround"] = m.surround;
        feature["map"] = to_array(m.map);
        features.append(feature);
    }
    out["features"] = features;
    out["input_size"] = py::make_tuple(maps.input_size.width, maps.input_size.height);
    out["map_level"] = maps.map_level;
    out["frame_index"] = maps.frame_index;
    out["pass_times"] = pass_times_of(maps.pass_times);
    return out;
}

using MapArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// A copy of one of a pipeline's maps, with where its pixels lie (Maps::to_input).
struct PlacedMap {
    Maps maps;
    cv::Mat map;
};
PlacedMap placed(const MapArray& map, std::pair<int, int> input_size, int map_level) {
    if (map.ndim() != 2) throw py::value_error("a 2-D map expected");
    PlacedMap p;
    p.maps.input_size = cv::Size(input_size.first, input_size.second);
    p.maps.map_level = map_level;
    p.map = cv::Mat(static_cast<int>(map.shape(0)), static_cast<int>(map.shape(1)), CV_32F, const_cast<float*>(map.data()));
    return p;
}

py::list attend_map(const MapArray& map, std::pair<int, int> input_size, int map_level, int count, float ior_radius) {
    const auto [maps, wrapped] = placed(map, input_size, map_level);
    py::list out;
    for (const Fixation& f : attend(maps, wrapped, count, FixationsConfig{.ior_radius = ior_radius}))
        out.append(py::make_tuple(f.position.x, f.position.y, f.value));
    return out;
}

py::dict describe(const FoveaMaps& f) {
    py::dict out;
    for (const auto& [name, map] : {std::pair{"S", &f.S}, {"F", &f.F}, {"difference", &f.difference}, {"I0", &f.I0},
                                    {"I1", &f.I1}, {"I2", &f.I2}, {"M", &f.M}, {"D", &f.D}, {"P", &f.P}, {"T", &f.T},
                                    {"E", &f.E}, {"H", &f.H}, {"W", &f.W}})
        out[name] = to_array(*map);
    py::list windows;
    for (const cv::Rect& w : f.windows) windows.append(py::make_tuple(w.x, w.y, w.width, w.height));
    out["windows"] = windows;
    out["centre"] = py::make_tuple(f.centre.x, f.centre.y);
    out["size"] = f.size;
    out["input_size"] = py::make_tuple(f.input_size.width, f.input_size.height);
    out["frame_index"] = f.frame_index;
    out["pass_times"] = pass_times_of(f.pass_times);
    return out;
}

TaskWeights as_weights(const py::dict& weights) {
    TaskWeights w;
    for (const auto& [key, value] : weights) {
        const auto name = py::str(key).cast<std::string>();
        const auto known = std::ranges::find(task_weight_names, name, [](const auto& entry) { return entry.first; });
        if (known == task_weight_names.end())
            throw py::key_error("fovea weights: unknown weight " + name + " (D, I0, I1, I2, M, E, P, T, H)");
        w.*(known->second) = value.cast<float>();
    }
    return w;
}

// The attention controller of a task file on its own pipeline; each step gives the decision as a
// timeline.jsonl line gives it (app/report/frame_json.hpp), parsed by Python's json.
class Controller {
public:
    Controller(const std::string& task_path, const Config& config, Backend backend)
        : task_(load_task(task_path)), controller_(task_.host, make_task(task_, task_path), Pipeline(config, backend)) {}

    std::string step(const cv::Mat& frame, bool view_moved, bool operation_done) {
        FrameContext context;
        context.view_moved = view_moved;
        context.operation_done = operation_done;
        const Decision decision = controller_.step(frame, context);
        FrameRecord record = to_record(decision, context, frame_++, controller_);
        record.ms = decision.ms;
        return to_json(record).dump();
    }
    std::string notice() const { return controller_.pipeline_notice(); }

private:
    TaskFile task_;
    AttentionController controller_;
    long frame_ = 0;
};

}  // namespace
}  // namespace saccade

PYBIND11_MODULE(_saccade, m) {
    using namespace saccade;
    m.doc() = "saccade's pipelines on numpy arrays; use the package saccade, which wraps this module.";
    static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
    static py::exception<DeviceLost> device_lost(m, "DeviceLost", error.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const DeviceLost& e) {
            device_lost(e.what());
        } catch (const Error& e) {
            error(e.what());
        }
    });

    m.def("version", [] { return std::string(version()); });
    m.def("to_input_size", [](const MapArray& map, std::pair<int, int> input_size, int map_level) {
        const auto [maps, wrapped] = placed(map, input_size, map_level);
        return to_array(to_input_size(wrapped, maps));
    });
    m.def("attend", &attend_map, py::arg("map"), py::arg("input_size"), py::arg("map_level"), py::arg("count"), py::arg("ior_radius"));
    m.def("git_commit", [] { return std::string(git_commit()); });
    m.def("devices", [] {
        py::list out;
        for (const DeviceInfo& d : list_vulkan_devices()) {
            py::dict device;
            device["index"] = d.index;
            device["name"] = d.name;
            device["type"] = d.type;
            device["driver"] = d.driver;
            device["api_version"] = d.api_version;
            device["has_compute_queue"] = d.has_compute_queue;
            device["chosen_by_default"] = d.chosen_by_default;
            out.append(device);
        }
        return out;
    });

    m.def(
        "selftest",
        [](int device, double tolerance_scale) {
            const DeviceInfo chosen = vulkan_device(device);
            py::gil_scoped_release release;
            return cli::selftest_report(chosen, tolerance_scale).dump();
        },
        py::arg("device") = -1, py::arg("tolerance_scale") = 1.0);
    bind_saliency_batch(m);

    py::class_<Pipeline>(m, "Pipeline")
        .def(py::init([](const py::object& config, const std::string& backend, int device, bool keep_features) {
                 return Pipeline(make_config(config), parse_backend(backend), {.keep_features = keep_features, .device = device});
             }),
             py::arg("config") = py::none(), py::arg("backend") = "cpu", py::arg("device") = -1, py::arg("keep_features") = false)
        .def(
            "process",
            [](Pipeline& self, const py::array& image) {
                py::array keep;
                const cv::Mat frame = as_frame(image, keep, "image");
                const Maps* maps = nullptr;
                {
                    py::gil_scoped_release release;
                    maps = &self.process(frame);
                }
                return describe(*maps);
            },
            py::arg("image"))
        .def("reset", &Pipeline::reset)
        .def_property_readonly("ior_radius", [](const Pipeline& self) { return self.config().fixations.ior_radius; })
        .def_property_readonly("backend", [](const Pipeline& self) { return to_string(self.backend()); })
        .def_property_readonly("notice", &Pipeline::notice)
        .def_property_readonly("device_memory_bytes", &Pipeline::device_memory_bytes);

    py::class_<Controller>(m, "Controller")
        .def(py::init([](const std::string& task, const py::object& config, const std::string& backend) {
                 return std::make_unique<Controller>(task, make_config(config), parse_backend(backend));
             }),
             py::arg("task"), py::arg("config") = py::none(), py::arg("backend") = "cpu")
        .def(
            "step",
            [](Controller& self, const py::array& image, bool view_moved, bool operation_done) {
                py::array keep;
                const cv::Mat frame = as_frame(image, keep, "image");
                std::string line;
                {
                    py::gil_scoped_release release;
                    line = self.step(frame, view_moved, operation_done);
                }
                return line;
            },
            py::arg("image"), py::kw_only(), py::arg("view_moved") = false, py::arg("operation_done") = false)
        .def_property_readonly("notice", &Controller::notice);

    py::class_<FoveaPipeline>(m, "FoveaPipeline")
        .def(py::init([](const py::object& config, const std::string& backend, int device) {
                 return FoveaPipeline(make_config(config), parse_backend(backend), {.device = device});
             }),
             py::arg("config"), py::arg("backend") = "cpu", py::arg("device") = -1)
        .def(
            "process",
            [](FoveaPipeline& self, const py::array& image, std::optional<std::pair<float, float>> centre,
               std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> T,
               std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> E,
               std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> H,
               std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> W, std::optional<py::dict> weights,
               std::optional<py::array> right) {
                py::array keep, keep_right;
                FoveaInputs inputs;
                if (centre) inputs.centre = cv::Point2f(centre->first, centre->second);
                inputs.T = as_region_map(T);
                inputs.E = as_region_map(E);
                inputs.H = as_region_map(H);
                inputs.W = as_region_map(W);
                if (weights) inputs.weights = as_weights(*weights);
                if (right) inputs.right = as_frame(*right, keep_right, "right");
                const cv::Mat frame = as_frame(image, keep, "image");
                const FoveaMaps* maps = nullptr;
                {
                    py::gil_scoped_release release;
                    maps = &self.process(frame, inputs);
                }
                return describe(*maps);
            },
            py::arg("image"), py::kw_only(), py::arg("centre") = py::none(), py::arg("T") = py::none(), py::arg("E") = py::none(),
            py::arg("H") = py::none(), py::arg("W") = py::none(), py::arg("weights") = py::none(), py::arg("right") = py::none())
        .def("reset", &FoveaPipeline::reset)
        .def_property_readonly("backend", [](const FoveaPipeline& self) { return to_string(self.backend()); })
        .def_property_readonly("notice", &FoveaPipeline::notice);
}
