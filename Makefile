# The two commands of the README. Each one installs what is missing (Debian packages), configures, builds and runs.
#   make run    the main job
#   make test   the whole test suite: release preset, then the asan-ubsan preset, then a bounded fuzz run of every
#               reader (the fuzz preset: clang, ASan + UBSan; docs/RELIABILITY.md)
.PHONY: run test

run:
	tools/install-deps build
	cmake --preset release
	cmake --build --preset release --target imin
	build/release/apps/imin/imin experiment --quick --scenarios ring --out results-quick

test:
	tools/install-deps all
	cmake --preset release
	cmake --build --preset release
	ctest --preset release
	cmake --preset asan-ubsan
	cmake --build --preset asan-ubsan
	ctest --preset asan-ubsan
	cmake --preset fuzz
	cmake --build --preset fuzz
	tools/fuzz --seconds 20
