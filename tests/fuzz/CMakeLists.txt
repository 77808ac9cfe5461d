# libFuzzer executables (preset "fuzz", clang): fuzz_<target>, run as
#   build-fuzz/tests/fuzz/fuzz_obj tests/fuzz/corpus/obj -max_total_time=60
# The corpus folders are replayed by core_tests (FuzzCorpus.*) in every build.
set(POLYSTREAM_FUZZ_TARGETS obj smf off ply stl sma smb attributes pscm pss)
foreach(target ${POLYSTREAM_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_main.cpp targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE POLYSTREAM_FUZZ_TARGET="${target}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE polystream::core)
endforeach()
