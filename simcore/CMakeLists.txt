# SPDX-License-Identifier: GPL-3.0-or-later
# simcore: config -> description -> running world. No GUI, no OpenGL.
add_library(simcore STATIC
    config/AttributeSchema.cpp
    config/CorrectionNotes.cpp
    config/Corrections.cpp
    config/Diagnostics.cpp
    config/ElementReader.cpp
    config/ModelParser.cpp
    config/Mirror.cpp
    config/MirrorElements.cpp
    config/ModelReferences.cpp
    config/ParseBody.cpp
    config/ParseContext.cpp
    config/ParseDriver.cpp
    config/ParseDataTarget.cpp
    config/ParseMuscle.cpp
    config/ParseReporter.cpp
    config/Plausibility.cpp
    config/SanityCheck.cpp
    config/ParseGeom.cpp
    config/ParseGlobal.cpp
    config/ParseJoint.cpp
    config/StringGrammar.cpp
    config/XmlReader.cpp
    model/Body.cpp
    model/geoms/Geom.cpp
    model/joints/AMotorJoint.cpp
    model/joints/BallJoint.cpp
    model/joints/FixedJoint.cpp
    model/joints/FloatingHingeJoint.cpp
    model/joints/HingeJoint.cpp
    model/joints/Joint.cpp
    model/joints/JointFactory.cpp
    model/joints/SliderJoint.cpp
    model/joints/UniversalJoint.cpp
    model/reporters/PositionReporter.cpp
    model/reporters/SwingClearanceAbortReporter.cpp
    model/reporters/TorqueReporter.cpp
    model/datatargets/DataTarget.cpp
    model/datatargets/ScalarDataTarget.cpp
    model/controllers/PIDTargetMatchController.cpp
    io/KinematicsFile.cpp
    model/controllers/PIDMuscleLengthController.cpp
    model/drivers/BoxCarDriver.cpp
    model/drivers/CyclicDriver.cpp
    model/drivers/Driver.cpp
    model/drivers/StepDriver.cpp
    model/muscles/DampedSpringMuscle.cpp
    model/muscles/MinettiAlexanderCompleteMuscle.cpp
    model/muscles/MinettiAlexanderExtendedMuscle.cpp
    model/muscles/MinettiAlexanderMuscle.cpp
    model/muscles/Muscle.cpp
    model/muscles/MuscleFactory.cpp
    model/muscles/UmbergerGerritsenMartinMuscle.cpp
    model/straps/CylinderWrapStrap.cpp
    model/straps/NPointStrap.cpp
    model/straps/Strap.cpp
    model/straps/TwoCylinderWrapStrap.cpp
    io/DumpFile.cpp
    io/InstallLayout.cpp
    io/OutputPaths.cpp
    io/RuntimeModule.cpp
    io/ModelStateAttributes.cpp
    io/ModelStateWriter.cpp
    io/StartPose.cpp
    mesh/MassProperties.cpp
    mesh/TriangleMesh.cpp
    scene/SceneBuilder.cpp
    sim/Posing.cpp
    sim/Simulation.cpp
)
target_include_directories(simcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simcore PUBLIC Qt6::Core Eigen3::Eigen PkgConfig::ODE ${CMAKE_DL_LIBS})
set_source_files_properties(io/RuntimeModule.cpp PROPERTIES
    COMPILE_DEFINITIONS "GAITSYM_MODULE_DIR=\"${GAITSYM_MODULE_DIR}\"")
set_source_files_properties(io/InstallLayout.cpp PROPERTIES
    COMPILE_DEFINITIONS "GAITSYM_DATA_DIR=\"${GAITSYM_DATA_DIR}\"")

# simcore_batch: genome templates (GaitSym 2014's smart substitution), genome and population
# files, and batch evaluation over worker processes or MPI ranks. It builds on simcore, and
# nothing in simcore depends on it. MPI itself is in the run-time module libgaitsym-mpi.so,
# loaded only by a batch that mpirun started.
add_library(simcore_batch STATIC
    batch/CNumber.cpp
    batch/Evaluator.cpp
    batch/Expression.cpp
    batch/GenomeFile.cpp
    batch/GenomeTemplate.cpp
    batch/MpiBatch.cpp
    batch/ResultsFile.cpp
    batch/WorkerPool.cpp
)
target_link_libraries(simcore_batch PUBLIC simcore)
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
    add_library(gaitsym-mpi MODULE batch/MpiModule.cpp)
    target_link_libraries(gaitsym-mpi PRIVATE MPI::MPI_C)
    set_target_properties(gaitsym-mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY
        ${GAITSYM_BUILD_MODULE_DIR} CXX_VISIBILITY_PRESET hidden)
    install(TARGETS gaitsym-mpi LIBRARY DESTINATION ${GAITSYM_INSTALL_MODULE_DIR})
else()
    message(STATUS "OpenMPI not found: gaitsym batch runs on one machine only")
endif()

# The optimiser: pagmo2's algorithms in the run-time module libgaitsym-optimise.so, loaded only by
# `gaitsym optimise` (pagmo2 brings TBB and Boost.Serialization, which a plain run does not map).
# The module sees the program only through OptimiserApi.h.
find_package(pagmo CONFIG)
if(pagmo_FOUND)
    add_library(gaitsym-optimise MODULE batch/PagmoOptimiser.cpp)
    target_link_libraries(gaitsym-optimise PRIVATE Pagmo::pagmo)
    set_target_properties(gaitsym-optimise PROPERTIES LIBRARY_OUTPUT_DIRECTORY
        ${GAITSYM_BUILD_MODULE_DIR} CXX_VISIBILITY_PRESET hidden)
    install(TARGETS gaitsym-optimise LIBRARY DESTINATION ${GAITSYM_INSTALL_MODULE_DIR})
else()
    message(STATUS "pagmo2 not found: gaitsym optimise is not built")
endif()

# Mesh reading with assimp. simcore reads meshes through MeshReader.h: the command line loads the
# reader from the run-time module libgaitsym-mesh.so when a model first needs one; the desktop
# application, the tests, the fuzzers and the benchmarks link simcore_meshes, which installs the
# same reader at start-up.
add_library(simcore_meshes OBJECT mesh/AssimpMeshReader.cpp mesh/LinkedMeshReader.cpp)
target_link_libraries(simcore_meshes PUBLIC simcore assimp::assimp)
add_library(gaitsym-mesh MODULE mesh/AssimpMeshReader.cpp)
target_compile_definitions(gaitsym-mesh PRIVATE GAITSYM_MESH_MODULE)
target_include_directories(gaitsym-mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitsym-mesh PRIVATE Eigen3::Eigen assimp::assimp)
set_target_properties(gaitsym-mesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GAITSYM_BUILD_MODULE_DIR}
    CXX_VISIBILITY_PRESET hidden)
install(TARGETS gaitsym-mesh LIBRARY DESTINATION ${GAITSYM_INSTALL_MODULE_DIR})

# In the sanitizer build, the fuzz targets (tests/fuzz) need simcore's edge coverage for
# libFuzzer's guidance. The instrumentation is inert in that build's other executables.
if(GAITSYM_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(simcore PRIVATE -fsanitize=fuzzer-no-link)
endif()
