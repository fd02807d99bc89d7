# One static library per subsystem; the executable only wires them together.
# Libraries without GL (core, camera, scene, ...) are what the unit tests link.
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(camera)
add_subdirectory(light)
add_subdirectory(material)
add_subdirectory(gfx)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(app)
