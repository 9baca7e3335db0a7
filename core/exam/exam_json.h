#pragma once
// The exam record as JSON and CSV (romscope exam show/export, docs/cli.md §2.2):
// {"id", "subject", "started_at", "ended_at", "examiner", "joint", "side", "protocol",
//  "device": {"model", "serial", "firmware"}, "software_version",
//  "calibration": {"sha256"[, "content"]} | null, ["carriers",] "notes", "measurements": [{"side",
//  "direction", "mode", "trial", "min_deg", "max_deg", "rom_deg", "confined", "sd_deg", "muscle",
//  "valid_fraction", "frames", "started_at", "duration_s"}], "recordings": [{"path", "sha256",
//  "frames"}], "traces": [{"side", "mode", "started_at", "bucket_s", "bucket_count"[, "buckets":
//  [[t_s, lo1, lo2, lo3, hi1, hi2, hi3], …]]}]}
// "muscle" is "M0".."M5" or null.
#include <string>

#include "core/exam/exam_record.h"

namespace romscope {

// indent < 0: one line. full: the calibration's and the carriers' JSON embedded as well, and
// every trace's buckets (export).
std::string examToJson(const ExamRecord& exam, int indent = 2, bool full = false);
// One row per measurement: exam,subject,started_at,joint,side,direction,mode,trial,min_deg,
// max_deg,rom_deg,confined,sd_deg,muscle,valid_fraction,frames
std::string examToCsv(const ExamRecord& exam);

}  // namespace romscope
