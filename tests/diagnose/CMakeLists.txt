# The diagnosis' numerical parts (adequacy test, signature, effect library): seconds.
graintwin_add_test(test_diagnose
  SOURCES test_adequacy.cpp test_effect_library.cpp
  LIBS graintwin::diagnose)

