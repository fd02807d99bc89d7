# One static library per subsystem; the executable only wires them together.
# Libraries without GL (core, camera, scene, ...) are what the unit tests link.
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(physics)
add_subdirectory(camera)
add_subdirectory(fur)
add_subdirectory(light)
add_subdirectory(material)
add_subdirectory(gfx)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(audio)
add_subdirectory(record)
add_subdirectory(demo)
add_subdirectory(app)
add_subdirectory(bench)

# The executable sits above both the demo's frame loop (app/) and the
# benchmark (bench/): it parses the command line and hands over to one.
add_executable(tribbles main.cpp)
target_link_libraries(tribbles PRIVATE tribbles_app tribbles_bench)
target_compile_definitions(tribbles PRIVATE TRIBBLES_VERSION="${PROJECT_VERSION}")
