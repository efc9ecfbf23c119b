# The two commands of the README. Both run the shared `deps` step first, so each works alone
# from a clean clone as root on a bare Debian 12 machine.
BUILD   ?= build
JOBS    ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: demo test deps build

deps:
	@bash tools/deps.sh

# A new build folder gets Ninja and clang (both installed by deps; tools/test.sh says why clang);
# an existing folder keeps the generator and compiler it was configured with.
build: deps
	cmake -S . -B $(BUILD) $(if $(wildcard $(BUILD)/CMakeCache.txt),,$(if $(shell command -v ninja),-G Ninja) \
	  $(if $(shell command -v clang++),-DCMAKE_CXX_COMPILER=clang++)) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/seatsim run cases/cami-sled.yaml -o out/cami-sled

# The suite in stages (tools/test.sh): Release build and tests, then a clang build with
# AddressSanitizer + UndefinedBehaviorSanitizer running the tests again beside 60 s of fuzzing of
# the case loader; each stage's wall time is printed at the end.
test:
	BUILD=$(BUILD) JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" bash tools/test.sh
