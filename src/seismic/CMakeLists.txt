# seiche::seismic — ground-motion records (CSV and PEER .AT2 readers, units, baseline
# correction) and the exact SDOF response (response spectra). Depends on core only.
add_library(seiche_seismic record.cpp record_reader.cpp baseline.cpp sdof.cpp)
target_link_libraries(seiche_seismic PUBLIC seiche_core PRIVATE seiche_warnings)
