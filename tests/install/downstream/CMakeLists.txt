# A downstream project, as a user writes one: it knows SFAE only through find_package(SFAE) of an
# installed tree (tests/install/check_install.sh installs one and builds this against it).
cmake_minimum_required(VERSION 3.16)
project(sfae_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(SFAE 0.1 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel)
add_executable(upper_lip_check upper_lip_check.cpp)
target_link_libraries(upper_lip_check PRIVATE SFAE::Filters ${VTK_LIBRARIES})
target_compile_definitions(upper_lip_check PRIVATE SFAE_INSTALLED_DATA_DIR="${SFAE_DATA_DIR}")
vtk_module_autoinit(TARGETS upper_lip_check MODULES ${VTK_LIBRARIES})
