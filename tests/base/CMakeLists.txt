# Tests of the base target: the range check and the parameter declaration machinery.
biped_test(param_schema_test SOURCES param_schema_test.cpp LIBS biped::base)
biped_test(range_check_test SOURCES range_check_test.cpp LIBS biped::base)
