svs_add_test(test_symbology SOURCES test_attitude.cpp LIBS svs::symbology LABELS symbology)
