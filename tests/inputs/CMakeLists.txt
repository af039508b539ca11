# The bad-input corpus: the files beside this list, MANIFEST, and their one driver.
flexstab_add_test(test_bad_inputs SOURCES test_bad_inputs.cpp)
