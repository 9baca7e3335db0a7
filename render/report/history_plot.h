#pragma once
// A PNG of a subject's ROM per direction over sessions (romscope history --plot): one line per
// direction and mode, the normal range as a dashed reference, dates on the x axis.
#include <string>
#include <vector>

#include "core/joints/catalogue.h"
#include "core/records/store.h"

namespace romscope::report {

// Throws InputError naming the file when it cannot be written.
void writeHistoryPlot(const std::string& png_path, const std::string& subject,
                      const JointPreset& preset, const std::vector<HistoryPoint>& points);

}  // namespace romscope::report
