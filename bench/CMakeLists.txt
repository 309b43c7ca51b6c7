# Google Benchmark targets and comparison scripts.
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE repose_model benchmark::benchmark)

# The sweep-design comparison reported in docs/model.md (a plain program: `design_study [SEEDS]`).
add_executable(design_study design_study.cpp)
target_link_libraries(design_study PRIVATE repose_model)

# DEM inner loop: one contact, and whole steps of the tiny drum.
add_executable(engine_bench engine_bench.cpp)
target_link_libraries(engine_bench PRIVATE repose_engine benchmark::benchmark)

# The closed-loop cases and false-discovery rates of docs/closed-loop.md (a plain program:
# `diagnosis_study [NULL_SETS]`).
add_executable(diagnosis_study diagnosis_study.cpp)
target_link_libraries(diagnosis_study PRIVATE repose_model)

# The speed-friction couplings of docs/closed-loop.md on study-shaped generated results (a plain
# program: `diagnosis_coupling [NULL_SETS] [COUPLED_SETS]`).
add_executable(diagnosis_coupling diagnosis_coupling.cpp)
target_link_libraries(diagnosis_coupling PRIVATE repose_model)
