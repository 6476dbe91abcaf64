# libFuzzer targets (clang only): scripts/fuzz configures build-fuzz/ with clang and
# -DARMTUNE_FUZZ=ON and runs each for a bounded time on the seed corpus in corpus/.
foreach(target design_file requirements cli)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES AUTOMOC OFF)
endforeach()
target_link_libraries(fuzz_design_file PRIVATE armtune_core)
target_link_libraries(fuzz_requirements PRIVATE armtune_core)
target_link_libraries(fuzz_cli PRIVATE armtune_cli)
