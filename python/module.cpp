// SPDX-License-Identifier: Apache-2.0
// The compiled half of the Python module `illum` (python/illum/__init__.py is the other):
// SceneDocument with NumPy float32 images that share the renderer's buffer, the explanations
// and `illum eval` as JSON text, illum::Error as illum.Error; an animation's frames and
// times. Rendering releases the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "illum/illum.h"

namespace py = pybind11;

namespace {

// An H×W×3 float32 array over `image`'s pixels, keeping them alive: no copy.
py::array_t<float> toArray(const illum::FloatImage& image) {
    auto* keep = new std::shared_ptr<float[]>(image.pixels);
    py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<float[]>*>(p); });
    const auto h = static_cast<py::ssize_t>(image.height);
    const auto w = static_cast<py::ssize_t>(image.width);
    const auto f = static_cast<py::ssize_t>(sizeof(float));
    return py::array_t<float>({h, w, py::ssize_t{3}}, {w * 3 * f, 3 * f, f}, image.pixels.get(),
                              owner);
}

}  // namespace

PYBIND11_MODULE(_illum, m) {
    m.doc() = "illum's compiled core; use the `illum` package";
    m.attr("__version__") = std::string(illum::kVersion);
    py::register_exception<illum::Error>(m, "Error", PyExc_ValueError);

    py::class_<illum::SceneDocument>(m, "SceneDocument")
        .def_static("open", &illum::SceneDocument::open, py::arg("path"))
        .def_static("parse", &illum::SceneDocument::parse, py::arg("yaml"),
                    py::arg("name") = "scene.yaml")
        .def_static("lecture", &illum::SceneDocument::lecture)
        .def("set", &illum::SceneDocument::set, py::arg("path"), py::arg("value"))
        .def_property_readonly("overrides", &illum::SceneDocument::overrides)
        .def_property_readonly("width", &illum::SceneDocument::width)
        .def_property_readonly("height", &illum::SceneDocument::height)
        .def_property_readonly("samples", &illum::SceneDocument::samples)
        .def_property_readonly("materials", &illum::SceneDocument::materialNames)
        .def_property_readonly("warnings", &illum::SceneDocument::warnings)
        .def_property_readonly("animated", &illum::SceneDocument::animated)
        .def_property_readonly("duration", &illum::SceneDocument::duration)
        .def_property_readonly("fps", &illum::SceneDocument::fps)
        .def_property_readonly("loop", &illum::SceneDocument::loops)
        .def_property_readonly("frame_count", &illum::SceneDocument::frameCount)
        .def_property_readonly("animated_paths", &illum::SceneDocument::animatedPaths)
        .def("frame_time", &illum::SceneDocument::frameTime, py::arg("frame"))
        .def(
            "render",
            [](const illum::SceneDocument& doc, std::optional<int> width, std::optional<int> height,
               std::optional<int> samples, int threads, const std::vector<std::string>& aovs,
               std::optional<double> time) {
                illum::RenderSettings settings;
                settings.width = width;
                settings.height = height;
                settings.samples = samples;
                settings.threads = threads;
                settings.aovs = aovs;
                settings.time = time;
                illum::Rendering r;
                {
                    const py::gil_scoped_release release;  // other Python threads run meanwhile
                    r = doc.render(settings);
                }
                py::dict out;
                out["image"] = toArray(r.image);
                for (const auto& [name, image] : r.aovs) out[py::str(name)] = toArray(image);
                out["seconds"] = r.seconds;
                return out;
            },
            py::arg("width") = py::none(), py::arg("height") = py::none(),
            py::arg("samples") = py::none(), py::arg("threads") = 0,
            py::arg("aovs") = std::vector<std::string>(), py::arg("time") = py::none())
        .def("explain_text", &illum::SceneDocument::explainText, py::arg("x"), py::arg("y"),
             py::arg("width") = py::none(), py::arg("height") = py::none(),
             py::arg("time") = py::none(), py::arg("lang") = "en")
        .def("explain_json", &illum::SceneDocument::explainJson, py::arg("x"), py::arg("y"),
             py::arg("width") = py::none(), py::arg("height") = py::none(),
             py::arg("time") = py::none());

    m.def("evaluate_probe", &illum::evaluateProbe, py::arg("probe"),
          py::arg("name") = "probe.yaml");
}
