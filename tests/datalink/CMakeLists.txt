svs_add_test(test_datalink SOURCES test_state_store.cpp LIBS svs::datalink LABELS datalink)
