#include "frames.hpp"

#include <opencv2/imgproc.hpp>

namespace neuroloop::python {

namespace {
// registered when first needed, not when the module loads: `import neuroloop` then works in an
// interpreter without NumPy, which only the arrays need
void register_event_dtype() {
    static const bool registered = [] {
        PYBIND11_NUMPY_DTYPE(sense::dvs_event, x, y, t_us, p);
        return true;
    }();
    (void)registered;
}
}  // namespace

pybind11::array_t<std::uint8_t> rgb_array(const cv::Mat& bgr) {
    pybind11::array_t<std::uint8_t> out({bgr.rows, bgr.cols, 3});
    cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, out.mutable_data());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return out;
}

pybind11::array events_array(const std::vector<sense::dvs_event>& events, std::size_t from) {
    register_event_dtype();
    from = std::min(from, events.size());
    pybind11::array_t<sense::dvs_event> out(static_cast<pybind11::ssize_t>(events.size() - from));
    std::copy(events.begin() + static_cast<std::ptrdiff_t>(from), events.end(), out.mutable_data());
    return std::move(out);
}

}  // namespace neuroloop::python
