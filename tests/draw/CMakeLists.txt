# Pictures of decisions and replay pages, through the real binary.
# decide --regions and --svg on every example, checked against the decision's JSON.
add_test(NAME decision_pictures
         COMMAND ${INTERVOTE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/decision_pictures.py
                 $<TARGET_FILE:intervote> ${PROJECT_SOURCE_DIR}/docs/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/pictures)
set_tests_properties(decision_pictures PROPERTIES TIMEOUT 120 LABELS "draw")
