# libFuzzer target for the link decoder (issue 15): clang only, since GCC has no libFuzzer. It
# compiles the protocol sources itself with the fuzzer and AddressSanitizer instrumentation
# rather than linking bps_core. Run: ./link_decoder_fuzzer -max_total_time=60 (not a CTest
# test: the suite's fuzzing is tests/core/link/protocol/decoder_fuzz_test.cpp, with a seed).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB BPS_LINK_PROTOCOL_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/core/link/protocol/*.cpp)
  add_executable(link_decoder_fuzzer link_decoder_fuzzer.cpp ${BPS_LINK_PROTOCOL_SOURCES})
  target_include_directories(link_decoder_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(link_decoder_fuzzer PRIVATE Boost::headers bps_warnings)
  target_compile_options(link_decoder_fuzzer PRIVATE -fsanitize=fuzzer,address -g -O1)
  target_link_options(link_decoder_fuzzer PRIVATE -fsanitize=fuzzer,address)
endif()
