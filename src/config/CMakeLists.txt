add_library(seiche_config schema.cpp document.cpp table_view.cpp origin.cpp schema_doc.cpp)
target_link_libraries(seiche_config PUBLIC seiche_core tomlplusplus::tomlplusplus
                      PRIVATE seiche_warnings)
