#pragma once
// The process's resident set size in kB (/proc/self/statm), 0 when it cannot be read: the soak
// test's and the acquisition bench's "memory flat" check.
#include <cstdio>
#include <unistd.h>

inline long rssKb() {
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}
