#pragma once

namespace armtune::ui {

/// The resident memory of this process in MB (VmRSS of /proc/self/status; 0 where that is not
/// available). For the start-up report and the benchmarks.
double residentMegabytes();

} // namespace armtune::ui
