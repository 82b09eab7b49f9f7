// converge.png: error against run time (log-log), one line per norm, each
// point labelled by its resolution n.
#pragma once

#include <string>
#include <vector>

#include "core/converge/converge.hpp"

namespace drum {

void write_converge_plot(const std::string& path, const std::string& case_name, const std::vector<ConvergeRow>& rows);

}  // namespace drum
