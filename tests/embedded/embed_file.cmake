# Writes a C header holding the bytes of a file as a 4-byte-aligned array, so a controller image can carry it.
# Usage: cmake -DINPUT=<file> -DOUTPUT=<header> -DNAME=<array name> -P embed_file.cmake
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR bytes "${digits} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," body "${hex}")
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){16})" "\\1\n    " body "${body}")
get_filename_component(name "${INPUT}" NAME)
file(WRITE "${OUTPUT}.tmp"
     "/* Generated from ${name} by embed_file.cmake; do not edit. */\n#define ${NAME}_BYTES ${bytes}\n"
     "static const uint8_t ${NAME}[${bytes}] __attribute__((aligned(4))) = {\n    ${body}\n};\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
