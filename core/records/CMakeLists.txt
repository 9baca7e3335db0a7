# SOCI (Debian's libsoci-dev, found in third_party/) with both back ends linked directly.
romscope_library(records
  SOURCES store_location.cpp store.cpp schema.cpp audit.cpp
          sql.cpp subject_rows.cpp exam_rows.cpp exam_load.cpp trace_rows.cpp exam_queries.cpp report_rows.cpp verify.cpp
  DEPS romscope::error romscope::exam romscope::io
  PRIVATE_DEPS SOCI::core SOCI::sqlite3 SOCI::postgresql)
# Debian's libsoci hides the type info of classes its headers use polymorphically
# (ref_counted_statement, …), which UBSan's vptr check must reference: that check is off for
# code that includes SOCI's headers.
# (a source property: it must come after the -fsanitize of romscope::build_flags)
if(ROMSCOPE_SANITIZE)
  get_target_property(records_sources romscope_records SOURCES)
  set_source_files_properties(${records_sources} PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
