# elementary: exp, log, pow, tanh, sigmoid, softplus and cos in double precision from + - * / and exact scalings,
# the same bits on every machine. A leaf: it includes nothing of the project and no libm function that IEEE does not
# require to be correctly rounded (tests/symbols/ checks the objects with nm). The kernel and the learner use it.
add_library(imin_elementary STATIC src/exponential.cpp src/activations.cpp src/trigonometric.cpp)
add_library(imin::elementary ALIAS imin_elementary)
target_include_directories(imin_elementary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
imin_target_defaults(imin_elementary)
