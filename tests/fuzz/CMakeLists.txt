# libFuzzer targets (clang; configured by the `fuzz` preset, run by tools/fuzz.sh), one per
# reader, each with its seed corpus in corpus/<target>/.
foreach(t fuzz_avl_reader fuzz_case_reader fuzz_nastran_bulk fuzz_op4_reader)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE flexstab_lib)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
