#include "core/converge/converge_plot.hpp"

#include "core/io/line_plot.hpp"

namespace drum {

void write_converge_plot(const std::string& path, const std::string& case_name, const std::vector<ConvergeRow>& rows) {
  io::LinePlot plot;
  plot.title = "converge " + case_name + ": error against run time";
  plot.x_label = "wall time [s]";
  plot.y_label = "error";
  plot.log_x = plot.log_y = true;
  io::Series l1{"L1", {}, {}, io::colours::blue, io::Marker::Circle, true};
  io::Series l2{"L2", {}, {}, io::colours::orange, io::Marker::Square, true};
  io::Series lmax{"max", {}, {}, io::colours::green, io::Marker::Triangle, true};
  for (const auto& r : rows) {
    l1.x.push_back(r.wall_s);
    l1.y.push_back(r.error_l1);
    l2.x.push_back(r.wall_s);
    l2.y.push_back(r.error_l2);
    lmax.x.push_back(r.wall_s);
    lmax.y.push_back(r.error_max);
  }
  plot.series = {l1, l2, lmax};
  io::write_line_plot_png(path, plot);
}

}  // namespace drum
