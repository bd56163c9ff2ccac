# seiche::run — the participant interface of the one time loop (participant.hpp) and the record
# of a participant's outputs that its checkpoint group keeps, and CSV histories sampled at
# exact times (sampled_history.hpp). sph and fem implement the
# interface; app drives it.
add_library(seiche_run output_record.cpp sampled_history.cpp)
target_link_libraries(seiche_run PUBLIC seiche_core seiche_io PRIVATE seiche_warnings)
