# The program's own logic: the configuration file and the interactive controls (no GL).
svs_add_test(test_app SOURCES test_config.cpp test_interactive.cpp
  LIBS svs::app svs::display LABELS app)
