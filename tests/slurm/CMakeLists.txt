# The Slurm executor on a real single-node Slurm cluster (slurm_executor_test.py): installs
# slurm-wlm and munge when missing and starts slurmctld/slurmd as root, so it is labelled `slurm`
# (ctest -L slurm); deploy/test.sh runs it. Its figures land in build/<preset>/slurm-test/. It
# starts first (COST) and runs beside the other tests: most of its minute is spent waiting on
# Slurm's scheduler, and it ran alone (RUN_SERIAL) until that was measured to pass beside them.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME slurm_executor_drills
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_executor_test.py
                 $<TARGET_FILE:repose> ${PROJECT_BINARY_DIR}/slurm-test)
set_tests_properties(slurm_executor_drills PROPERTIES LABELS slurm TIMEOUT 1200 COST 10000
                     SKIP_RETURN_CODE 77)
