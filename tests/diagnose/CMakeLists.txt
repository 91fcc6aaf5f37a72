# The diagnosis' numerical parts (adequacy test, signature, effect library, judgement) and
# its outputs from results made by hand: under a second.
graintwin_add_test(test_diagnose
  SOURCES test_adequacy.cpp test_effect_library.cpp test_judgement.cpp
    test_diagnosis_outputs.cpp
  LIBS graintwin::diagnose)

# graintwin diagnose end to end (bash SCRIPT GRAINTWIN SOURCE_DIR): bad input refused before
# any run; the null case (the model is the truth) killed and resumed, its verdict "no missing
# effect" (about 5 min on 2 cores). The heavy cases: diagnose_cases.sh (not in CTest).
foreach(script cli_diagnose_inputs diagnose_null)
  add_test(NAME ${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${script} PROPERTIES ENVIRONMENT "GOMP_SPINCOUNT=1000" LABELS diagnose)
endforeach()
