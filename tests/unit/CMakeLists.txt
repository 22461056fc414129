intervote_test(test_smoke smoke_test.cpp)
