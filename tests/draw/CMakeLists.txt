# Pictures of decisions and replay pages, through the real binary.
# decide --regions and --svg on every example, checked against the decision's JSON.
add_test(NAME decision_pictures
         COMMAND ${INTERVOTE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/decision_pictures.py
                 $<TARGET_FILE:intervote> ${PROJECT_SOURCE_DIR}/docs/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/pictures)
set_tests_properties(decision_pictures PROPERTIES TIMEOUT 120 LABELS "draw")

# The replay page in headless Chromium: every frame stepped through and checked by the page, no
# console message, a screenshot's pixels show the grid. Skipped (77) only when no Chromium is
# installed; scripts/setup installs it.
add_test(NAME replay_browser
         COMMAND ${INTERVOTE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser.py
                 $<TARGET_FILE:intervote> ${CMAKE_CURRENT_BINARY_DIR}/replay)
set_tests_properties(replay_browser PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                     LABELS "draw;browser")
