# The Slurm executor on a real single-node Slurm cluster (slurm_executor_test.py): installs
# slurm-wlm and munge when missing and starts slurmctld/slurmd as root, so it is labelled `slurm`
# (ctest -L slurm); deploy/test.sh runs it. Its figures land in build/<preset>/slurm-test/.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME slurm_executor_drills
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_executor_test.py
                 $<TARGET_FILE:repose> ${PROJECT_BINARY_DIR}/slurm-test)
set_tests_properties(slurm_executor_drills PROPERTIES LABELS slurm TIMEOUT 1200 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)
