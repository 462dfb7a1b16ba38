# The MPEG-4 core: tables, FAPU and length units, FAP sequences and .fap files, the reader of the
# JSON data files (values with their lines, typed accessors), diagnostics, the data folder, and the
# small maths every layer uses (sfaeMath.h). No VTK here, so the filters, the widgets and the app
# all ask the same tables. Its headers are public: the algorithms' headers include sfaeFapFrame.h.
set(sfae_core_sources
  sfaeDataPath.cpp
  sfaeDiagnostics.cpp
  sfaeFapFile.cpp
  sfaeFapFileWriter.cpp
  sfaeFapSequence.cpp
  sfaeFapu.cpp
  sfaeJsonDocument.cpp
  sfaeJsonParse.cpp
  sfaeMpeg4Tables.cpp)
set(sfae_core_headers
  sfaeDataPath.h
  sfaeDiagnostics.h
  sfaeFapFile.h
  sfaeFapFrame.h
  sfaeFapRecords.h
  sfaeFapSequence.h
  sfaeFapu.h
  sfaeJsonDocument.h
  sfaeJsonParse.h
  sfaeMath.h
  sfaeMpeg4Tables.h)
add_library(sfae_core STATIC ${sfae_core_sources} ${sfae_core_headers})
set_target_properties(sfae_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sfae_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfae>)
target_link_libraries(sfae_core PUBLIC nlohmann_json::nlohmann_json)
# The data folder: the source tree's while it is there (a build tree), else the installed copy.
target_compile_definitions(sfae_core PRIVATE
  SFAE_SOURCE_DATA_DIR="${SFAE_SOURCE_DATA_DIR}"
  SFAE_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sfae/data")
# The filters module links it publicly, so it travels in the module's export set.
install(TARGETS sfae_core EXPORT SFAEModules ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${sfae_core_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfae)
