# libFuzzer target for the NDI reply path (clang only; tests/CMakeLists.txt guards the include).
# The codec sources are compiled into the fuzzer itself with the fuzzer and sanitizer flags, so
# no other target gets them. `ctest -R fuzz_replies_short` runs it 20 s on tests/fuzz/corpus;
# tests/fuzz/run_fuzz.sh builds a separate clang tree and runs it longer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

set(ROMSCOPE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer -g)
set(ndi_dir ${PROJECT_SOURCE_DIR}/core/ndi)
add_executable(romscope_fuzz_replies
  fuzz_replies.cpp
  ${ndi_dir}/crc.cpp ${ndi_dir}/codec_command.cpp ${ndi_dir}/codec_framer.cpp
  ${ndi_dir}/codec_replies.cpp ${ndi_dir}/codec_tracking.cpp ${ndi_dir}/codec_bx.cpp)
target_include_directories(romscope_fuzz_replies PRIVATE ${PROJECT_SOURCE_DIR})
# tracker_frame.h includes carrier.h, which includes Eigen (header only, nothing compiled)
target_link_libraries(romscope_fuzz_replies PRIVATE Eigen3::Eigen)
target_compile_options(romscope_fuzz_replies PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
target_link_options(romscope_fuzz_replies PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
romscope_warnings(romscope_fuzz_replies)

# New inputs go to a scratch folder in the build tree; the seed corpus in the source tree is
# only read. Crash reproducers land in the build folder.
set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_work)
file(MAKE_DIRECTORY ${fuzz_work})
add_test(NAME fuzz_replies_short
         COMMAND romscope_fuzz_replies -max_total_time=20 -timeout=10 -rss_limit_mb=2048
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/replies.dict
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ -print_final_stats=1
                 ${fuzz_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_replies_short PROPERTIES TIMEOUT 120 LABELS fuzz)

# The C3D reader: the io sources it needs, compiled with the fuzzer flags. `ctest -R
# fuzz_c3d_short` runs it 10 s on tests/fuzz/corpus_c3d (files written by romscope's writer).
set(io_dir ${PROJECT_SOURCE_DIR}/core/io)
add_executable(romscope_fuzz_c3d
  fuzz_c3d.cpp ${io_dir}/c3d_read.cpp ${io_dir}/c3d_params.cpp ${io_dir}/c3d_write.cpp
  ${io_dir}/json_text.cpp ${io_dir}/trc_read.cpp ${io_dir}/trc_rows.cpp ${io_dir}/mapped_file.cpp
  ${io_dir}/output_file.cpp)
target_include_directories(romscope_fuzz_c3d PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(romscope_fuzz_c3d PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(romscope_fuzz_c3d PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
target_link_options(romscope_fuzz_c3d PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
romscope_warnings(romscope_fuzz_c3d)
set(fuzz_c3d_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_c3d_work)
file(MAKE_DIRECTORY ${fuzz_c3d_work})
add_test(NAME fuzz_c3d_short
         COMMAND romscope_fuzz_c3d -max_total_time=10 -timeout=10 -rss_limit_mb=2048
                 -max_len=65536 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
                 -print_final_stats=1 ${fuzz_c3d_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_c3d
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_c3d_short PROPERTIES TIMEOUT 120 LABELS fuzz)

# --- the file parsers ------------------------------------------------------------------------
# TRC, carriers / marker sets, calibration and pointer files, recordings and .rom tool
# definitions. The parser sources they share are compiled once, with the fuzzer's coverage and
# the sanitizers, into romscope_fuzz_parsers; each target adds its own LLVMFuzzerTestOneInput.
# `ctest -R fuzz_` runs each 8 s on its seed corpus tests/fuzz/corpus_<name> (valid files).
set(cal_dir ${PROJECT_SOURCE_DIR}/core/calibration)
set(core_dir ${PROJECT_SOURCE_DIR}/core)
add_library(romscope_fuzz_parsers OBJECT
  ${io_dir}/trc_read.cpp ${io_dir}/trc_rows.cpp ${io_dir}/mapped_file.cpp ${io_dir}/trc_write.cpp
  ${io_dir}/json_text.cpp ${io_dir}/marker_set.cpp
  ${io_dir}/carrier_json.cpp ${io_dir}/recording.cpp ${io_dir}/utc_time.cpp ${io_dir}/output_file.cpp
  ${cal_dir}/calibration_file.cpp ${cal_dir}/pointer_file.cpp ${ndi_dir}/rom_file.cpp
  ${core_dir}/tracking/carrier.cpp ${core_dir}/joints/segment.cpp ${core_dir}/joints/landmark.cpp
  ${core_dir}/joints/catalogue.cpp ${core_dir}/joints/vocabulary.cpp ${core_dir}/joints/language.cpp
  ${core_dir}/geometry/euler.cpp ${core_dir}/error/error.cpp)
target_include_directories(romscope_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romscope_fuzz_parsers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(romscope_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
romscope_warnings(romscope_fuzz_parsers)

foreach(name trc carriers calibration recording rom)
  add_executable(romscope_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(romscope_fuzz_${name} PRIVATE romscope_fuzz_parsers)
  target_compile_options(romscope_fuzz_${name} PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
  target_link_options(romscope_fuzz_${name} PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
  romscope_warnings(romscope_fuzz_${name})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}_work)
  add_test(NAME fuzz_${name}_short
           COMMAND romscope_fuzz_${name} -max_total_time=8 -timeout=10 -rss_limit_mb=2048
                   -malloc_limit_mb=1024 -max_len=65536
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- -print_final_stats=1
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}_work
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_${name}_short PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()

# The PDF signature reader and signer (core/sign), what `romscope verify` runs on any PDF it is
# handed. `ctest -R fuzz_pdfsig_short` runs it 8 s on tests/fuzz/corpus_pdfsig (a small PDF,
# signed and not).
set(sign_dir ${PROJECT_SOURCE_DIR}/core/sign)
add_executable(romscope_fuzz_pdfsig
  fuzz_pdfsig.cpp ${sign_dir}/pdf_signature.cpp ${sign_dir}/pdf_structure.cpp
  ${sign_dir}/signing_key.cpp ${io_dir}/sha256.cpp)
target_include_directories(romscope_fuzz_pdfsig PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(romscope_fuzz_pdfsig PRIVATE OpenSSL::Crypto)
target_compile_options(romscope_fuzz_pdfsig PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
target_link_options(romscope_fuzz_pdfsig PRIVATE ${ROMSCOPE_FUZZ_FLAGS})
romscope_warnings(romscope_fuzz_pdfsig)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_pdfsig_work)
add_test(NAME fuzz_pdfsig_short
         COMMAND romscope_fuzz_pdfsig -max_total_time=8 -timeout=10 -rss_limit_mb=2048
                 -max_len=65536 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/pdfsig-
                 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/corpus_pdfsig_work
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_pdfsig
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_pdfsig_short PROPERTIES TIMEOUT 120 LABELS fuzz)
