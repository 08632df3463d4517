# Seeded fuzzing of our styles' input (fuzz_styles.py): the kept corpus is replayed on 1 and 2
# ranks; every case must end as recorded (an ERROR line or a clean run), never in a crash, a
# hang, NaN in thermo or a stop without a message. JSON line fuzz_replay (value = inputs tried).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME fuzz_replay
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_styles.py replay
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus.jsonl --bplbm $<TARGET_FILE:bplbm>
                 --mpiexec ${MPIEXEC_EXECUTABLE} --ranks 1,2 --jobs 2)
set_tests_properties(fuzz_replay PROPERTIES LABELS "validation;mpi" TIMEOUT 1200 PROCESSORS 2
                     ENVIRONMENT "BPLBM_TEST=fuzz_replay")
