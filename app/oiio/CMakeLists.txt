# libsfae_oiio: TIFF and EXR frames through OpenImageIO, loaded by sfae only when asked for
# (sfaeOiioEncoder.h says why). It sits beside the other libraries, in lib/ next to bin/.
add_library(sfae_oiio MODULE sfaeOiioEncoder.cpp)
target_link_libraries(sfae_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(sfae_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS sfae_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
