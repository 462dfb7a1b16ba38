# SFAE::Filters, the VTK module: the VTK algorithms (algorithms/) and the libraries they stand on,
# each in its own folder and listed here by name:
#   core/        the MPEG-4 core, plain C++ (its own static library, sfae_core: core/CMakeLists.txt)
#   face/        the generator of the built-in neutral face (plain C++: vertices, triangles, labels)
#   rig/         the deformation maths (no VTK data model) and the derivation of a loaded head's rig
#   config/      the readers of the data files: the rig, influence, feature points, effect calibration
#   io/          mesh files in and out (OBJ, PLY, VTK, VTP), a loaded head's model, glTF, WAV
#   checks/      the model checks and the fold checker
#   live/        the live protocol of sfae serve: the messages a client sends
#   speech/      the speech side: phoneme timings from text-to-speech and other tools' files, and
#                the coarticulation that turns them into lip FAPs
#   algorithms/  the vtkPolyDataAlgorithm subclasses and what only they use
# Public (installed, for a downstream find_package(SFAE)): the algorithm classes (among them
# vtkSFAEFacePipeline, the whole chain as one algorithm) and sfaeFacePipeline.h. Everything else
# is private to the build of this project.
set(sfae_filter_classes
  algorithms/vtkSFAEAuxiliaryDeformFilter
  algorithms/vtkSFAEEffectFilter
  algorithms/vtkSFAEFaceSource
  algorithms/vtkSFAEFacePipeline
  algorithms/vtkSFAEFapDeformFilter
  algorithms/vtkSFAEFapSequence
  algorithms/vtkSFAEFapTable
  algorithms/vtkSFAEFurrowFilter
  algorithms/vtkSFAEHeadPoseFilter
  algorithms/vtkSFAELatticeSource
  algorithms/vtkSFAEPointNormals
  algorithms/vtkSFAEWrinkleFilter)
set(sfae_filter_public_headers
  algorithms/sfaeFacePipeline.h)
set(sfae_filter_sources
  algorithms/sfaeArrayRecycler.cpp
  algorithms/sfaeFacePipeline.cpp
  algorithms/sfaeFxFoldGuard.cpp
  algorithms/sfaeFxFurrowLine.cpp
  algorithms/sfaeFxModel.cpp
  algorithms/sfaeVtkMessages.cpp
  checks/sfaeFoldCheck.cpp
  checks/sfaeModelCheck.cpp
  config/sfaeCalibrationSlot.cpp
  config/sfaeFeaturePointFile.cpp
  config/sfaeFxCalibration.cpp
  config/sfaeInfluenceConfig.cpp
  config/sfaeRigConfig.cpp
  face/sfaeFaceLabels.cpp
  face/sfaeFaceParams.cpp
  face/sfaeFaceParts.cpp
  face/sfaeFaceShape.cpp
  face/sfaeFaceSkin.cpp
  io/sfaeCaptureCsv.cpp
  io/sfaeWavFile.cpp
  live/sfaeLiveMessage.cpp
  io/sfaeGltfRig.cpp
  io/sfaeGltfWriter.cpp
  io/sfaeMeshIO.cpp
  io/sfaeMeshTransfer.cpp
  io/sfaeModelLoader.cpp
  io/sfaeObjReader.cpp
  io/sfaePlyHeader.cpp
  io/sfaeWavFile.cpp
  rig/sfaeDerivedRig.cpp
  rig/sfaeHighLevelFaps.cpp
  rig/sfaeRigModel.cpp
  rig/sfaeShapeSet.cpp
  speech/sfaeCoarticulation.cpp
  speech/sfaeEspeak.cpp
  speech/sfaeNonVerbal.cpp
  speech/sfaePhonemeTable.cpp
  speech/sfaePhonemeTrack.cpp
  speech/sfaeSpeechModel.cpp
  speech/sfaeTimingFiles.cpp)
set(sfae_filter_private_headers
  algorithms/sfaeArrayRecycler.h
  algorithms/sfaeFilterOutput.h
  algorithms/sfaeFxFoldGuard.h
  algorithms/sfaeFxFurrowLine.h
  algorithms/sfaeFxModel.h
  algorithms/sfaeModelArrays.h
  algorithms/sfaeVtkMessages.h
  checks/sfaeFoldCheck.h
  checks/sfaeModelCheck.h
  config/sfaeCalibrationSlot.h
  config/sfaeFeaturePointFile.h
  config/sfaeFxCalibration.h
  config/sfaeInfluenceConfig.h
  config/sfaeRigConfig.h
  face/sfaeFaceBuild.h
  face/sfaeFaceBuilder.h
  face/sfaeFaceLabelSteps.h
  face/sfaeFaceParamSteps.h
  face/sfaeFaceParams.h
  face/sfaeFaceShape.h
  face/sfaeFaceSkinSteps.h
  io/sfaeCaptureCsv.h
  io/sfaeWavFile.h
  live/sfaeLiveMessage.h
  io/sfaeGltfRig.h
  io/sfaeGltfWriter.h
  io/sfaeMeshIO.h
  io/sfaeMeshTransfer.h
  io/sfaeModelLoader.h
  io/sfaeObjReader.h
  io/sfaePlyHeader.h
  io/sfaeWavFile.h
  rig/sfaeDerivedRig.h
  rig/sfaeDerivedRigSteps.h
  rig/sfaeHighLevelFaps.h
  rig/sfaeInfluenceWeight.h
  rig/sfaeRigModel.h
  rig/sfaeRigModelSteps.h
  rig/sfaeShapeSet.h
  speech/sfaeCoarticulation.h
  speech/sfaeEspeak.h
  speech/sfaeNonVerbal.h
  speech/sfaePhonemeTable.h
  speech/sfaePhonemeTrack.h
  speech/sfaeSpeechModel.h
  speech/sfaeTimingFiles.h)
vtk_module_add_module(SFAE::Filters
  CLASSES ${sfae_filter_classes}
  HEADERS ${sfae_filter_public_headers}
  SOURCES ${sfae_filter_sources}
  PRIVATE_HEADERS ${sfae_filter_private_headers})
# Headers are included by file name (every name is unique); inside this build each folder is on
# the include path. An installed SFAE has the public headers in one folder, include/sfae.
foreach(dir IN ITEMS algorithms checks config face io live rig speech)
  vtk_module_include(SFAE::Filters PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${dir}>")
endforeach()
vtk_module_link(SFAE::Filters PUBLIC sfae_core)
# The face source reads its parameters with nlohmann-json and uses GLM vectors internally.
vtk_module_link(SFAE::Filters PRIVATE nlohmann_json::nlohmann_json glm::glm)
# The glTF export (io/sfaeGltf*.cpp) writes through Debian's tinygltf library (libtinygltf-dev).
find_package(TinyGLTF REQUIRED)
vtk_module_link(SFAE::Filters PRIVATE TinyGLTF::TinyGLTF)
# Text-to-speech (speech/sfaeEspeak.cpp) through Debian's eSpeak NG library (libespeak-ng-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
vtk_module_link(SFAE::Filters PRIVATE PkgConfig::ESPEAK_NG)
