# Copies the shaders to DST and puts a mistake on line 3 of room.frag.
file(REMOVE_RECURSE "${DST}")
file(COPY "${SRC}/" DESTINATION "${DST}")
file(STRINGS "${SRC}/room.frag" lines)
list(INSERT lines 2 "this is not glsl;")
list(JOIN lines "\n" text)
file(WRITE "${DST}/room.frag" "${text}\n")
