# Ground-motion records and the SDOF response. Verification tests state their reference and
# tolerance in the source.
seiche_add_test(test_seismic SOURCES test_record_reader.cpp test_sdof.cpp test_ground_motion.cpp LIBS seiche_seismic)
