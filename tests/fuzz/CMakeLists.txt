# libFuzzer programs (clang only; run by tools/ci-extra.sh for a bounded time each).
# The caller's CMAKE_CXX_FLAGS carry -fsanitize=fuzzer-no-link,address,undefined so that
# the libraries are instrumented too; only the kernel and the checker are needed.
foreach(t polygon_text polygon_json finger certificate)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE grasp_kernel grasp::certify)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
