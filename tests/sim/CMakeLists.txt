svs_add_test(test_sim SOURCES test_scripted_flight.cpp LIBS svs::sim LABELS sim)
