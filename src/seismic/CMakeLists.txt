# seiche::seismic — ground-motion records (CSV and PEER .AT2 readers, units, baseline
# correction), the exact SDOF response (response spectra), and the ground motion of a case
# (records and analytic motions, the top-level [[ground_motion]] schema and reader, its history).
# Depends on core, config and io only (never on sph or fem, which both use it).
add_library(seiche_seismic record.cpp record_reader.cpp baseline.cpp sdof.cpp ground_motion.cpp
                           ground_motion_input.cpp schema.cpp)
target_link_libraries(seiche_seismic PUBLIC seiche_core seiche_config PRIVATE seiche_io
                                            seiche_warnings)
