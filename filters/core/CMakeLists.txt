# The MPEG-4 core: tables, FAPU, FAP sequences and .fap files, calibration data. No VTK here, so
# the filters, the widgets and the app all ask the same tables.
file(GLOB sfae_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfae_core STATIC ${sfae_core_sources})
set_target_properties(sfae_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sfae_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfae>)
target_link_libraries(sfae_core PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(sfae_core PUBLIC
  $<BUILD_INTERFACE:SFAE_SOURCE_DATA_DIR="${SFAE_SOURCE_DATA_DIR}">)
# The filters module links it publicly, so it travels in the module's export set.
install(TARGETS sfae_core EXPORT SFAEModules ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
