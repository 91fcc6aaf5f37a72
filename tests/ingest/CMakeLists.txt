graintwin_add_test(test_ingest
  SOURCES test_sha256.cpp test_csv.cpp
  LIBS graintwin::ingest)
