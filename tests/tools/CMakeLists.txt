# tools/report.py on a synthetic results tree with known answers (Debian's python3 has matplotlib).
add_test(NAME tools.report_numbers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py -v)
set_tests_properties(tools.report_numbers PROPERTIES TIMEOUT 120)
# tools/generalization.py seeds and compare: the over-seeds tables of docs/GENERALIZATION.md.
add_test(NAME tools.generalization_seeds
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/generalization_test.py -v)
set_tests_properties(tools.generalization_seeds PROPERTIES TIMEOUT 60)
