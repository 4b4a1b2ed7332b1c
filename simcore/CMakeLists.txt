# simcore: config -> description -> running world. No GUI, no OpenGL.
add_library(simcore STATIC
    config/CorrectionNotes.cpp
    config/Corrections.cpp
    config/Diagnostics.cpp
    config/ElementReader.cpp
    config/ModelParser.cpp
    config/ParseBody.cpp
    config/ParseContext.cpp
    config/ParseDriver.cpp
    config/ParseDataTarget.cpp
    config/ParseMuscle.cpp
    config/ParseReporter.cpp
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
    io/ModelStateWriter.cpp
    mesh/MassProperties.cpp
    mesh/TriangleMesh.cpp
    scene/SceneBuilder.cpp
    sim/Simulation.cpp
)
target_include_directories(simcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simcore PUBLIC Qt6::Core Eigen3::Eigen PkgConfig::ODE assimp::assimp)

# In the sanitizer build, the fuzz targets (tests/fuzz) need simcore's edge coverage for
# libFuzzer's guidance. The instrumentation is inert in that build's other executables.
if(GAITSYM_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(simcore PRIVATE -fsanitize=fuzzer-no-link)
endif()
