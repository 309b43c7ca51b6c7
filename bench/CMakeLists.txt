# Google Benchmark targets and comparison scripts.
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE repose_model benchmark::benchmark)

# The sweep-design comparison reported in docs/model.md (a plain program: `design_study [SEEDS]`).
add_executable(design_study design_study.cpp)
target_link_libraries(design_study PRIVATE repose_model)
