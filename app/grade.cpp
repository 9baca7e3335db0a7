// romscope grade: CN-2016 C.7 joint-function loss (or % of normal) for one joint, from readings on
// the command line or from a stored exam's passive trials. Bad input names the argument and exits
// 2; a missing exam or one that lacks trials exits 1.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "app/grade_cli.h"
#include "app/grade_text.h"
#include "core/exam/exam_record.h"
#include "core/grading/exam_grading.h"
#include "core/grading/grade_json.h"
#include "core/records/store.h"

namespace romscope::app {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// "Internal-Rotation" → "internal_rotation"
std::string slug(const std::string& text) {
  std::string out = trimmed(text);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '-' || c == ' ') c = '_';
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

struct Item {
  std::string direction, value;
};

// DIR=VALUE items of one option (its values may also be comma-separated lists), each direction
// once and one of the joint's.
std::vector<Item> items(const std::vector<std::string>& values, const std::string& option,
                        Joint joint) {
  const std::vector<std::string> known = gradedDirections(joint);
  std::vector<Item> out;
  std::set<std::string> seen;
  for (const std::string& value : values) {
    std::size_t start = 0;
    while (start <= value.size()) {
      const std::size_t comma = std::min(value.find(',', start), value.size());
      const std::string item = trimmed(value.substr(start, comma - start));
      start = comma + 1;
      if (item.empty()) continue;
      const auto eq = item.find('=');
      if (eq == std::string::npos)
        throw UsageError(option + ": \"" + item + "\" is not DIRECTION=VALUE");
      Item it{slug(item.substr(0, eq)), trimmed(item.substr(eq + 1))};
      if (std::find(known.begin(), known.end(), it.direction) == known.end())
        throw UsageError(option + ": the " + std::string(jointName(joint)) +
                         " has no direction \"" + it.direction + "\" (" + joined(known) + ")");
      if (!seen.insert(it.direction).second)
        throw UsageError(option + ": " + it.direction + " is given twice");
      out.push_back(it);
    }
  }
  return out;
}

DegreesByDirection degrees(const std::vector<std::string>& values, const std::string& option,
                           Joint joint, bool non_negative = false) {
  DegreesByDirection out;
  for (const Item& it : items(values, option, joint))
    out[it.direction] = gradeDegrees(option, it.direction, it.value, non_negative);
  return out;
}

std::map<std::string, int> muscles(const std::vector<std::string>& values, Joint joint) {
  std::map<std::string, int> out;
  for (const Item& it : items(values, "--muscle", joint)) {
    const auto grade = parseMuscleGrade(it.value);
    if (!grade)
      throw UsageError("--muscle: \"" + it.direction + "=" + it.value +
                       "\": the muscle grade is M0–M5");
    out[it.direction] = *grade;
  }
  return out;
}

// C.7 divides by the joint's directions: every one must have a reading.
void requireAll(const DegreesByDirection& rom, const std::string& option, Joint joint) {
  std::vector<std::string> missing;
  for (const std::string& d : gradedDirections(joint))
    if (!rom.count(d)) missing.push_back(d);
  if (!missing.empty())
    throw UsageError(option + ": CN-2016 grades the " + std::string(jointName(joint)) +
                     " over all its directions; missing " + joined(missing));
}

GradeRequest requestFromOptions(const GradeOptions& o, Standard standard) {
  if (o.joint.empty() || o.rom.empty())
    throw UsageError("give --joint J --rom DIRECTION=DEG,… or --exam ID");
  const auto joint = parseJoint(o.joint);
  if (!joint) throw UsageError("--joint: unknown joint \"" + o.joint + "\"");
  if (gradedDirections(*joint).empty())
    throw UsageError("--joint " + o.joint +
                     ": grade covers shoulder, elbow, wrist, hip, knee and ankle (CN-2016 C.7 "
                     "grades the large limb joints)");
  GradeRequest r;
  r.standard = standard;
  r.joint = *joint;
  r.injured.rom_deg = degrees(o.rom, "--rom", *joint);
  r.injured.muscle = muscles(o.muscle, *joint);
  r.injured.sd_deg = degrees(o.sd, "--sd", *joint, true);
  if (!o.contralateral.empty()) {
    r.contralateral = SideReadings{};
    r.contralateral->rom_deg = degrees(o.contralateral, "--contralateral", *joint);
  }
  if (standard == Standard::Cn2016) {
    requireAll(r.injured.rom_deg, "--rom", *joint);
    if (r.contralateral) requireAll(r.contralateral->rom_deg, "--contralateral", *joint);
  }
  return r;
}

GradeRequest requestFromExam(const GradeOptions& o, Standard standard) {
  auto store = Store::open(resolveStoreLocation(o.db), "", Store::Access::ReadOnly);
  const auto exam = store->exam(*o.exam_id);
  if (!exam)
    throw StoreError("no exam " + std::to_string(*o.exam_id) + " in " + store->description() +
                     " (romscope exam list shows them)");
  return gradeRequestFromExam(*exam, standard);
}

void print(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
}

// Readings that cannot be graded are a usage error (exit 2), as they always were; an exam that
// gives no request (requestFromExam: GradeError) is bad data (exit 1).
template <class Result>
Result gradedOrUsage(Result (*grade)(const GradeRequest&), const GradeRequest& request) {
  try {
    return grade(request);
  } catch (const GradeError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int runGrade(const GradeOptions& o) {
  const auto standard = parseStandard(o.standard);
  if (!standard) throw UsageError("--standard is cn2016 or aaos (got \"" + o.standard + "\")");
  GradeRequest request;
  try {
    request = o.exam_id ? requestFromExam(o, *standard) : requestFromOptions(o, *standard);
  } catch (const GradeError& e) {  // typed readings: usage; an exam's: bad data
    if (!o.exam_id) throw UsageError(e.what());
    throw;
  }
  if (*standard == Standard::Aaos) {
    const AaosResult result = gradedOrUsage(gradeAaos, request);
    print(o.json ? aaosToJson(result) : aaosText(result));
  } else {
    const GradeResult result = gradedOrUsage(gradeCn2016, request);
    print(o.json ? gradeToJson(result) : gradeText(result));
  }
  return kExitOk;
}

}  // namespace romscope::app
