# The two commands of the README. Both run the shared `deps` step first, so each works alone
# from a clean clone as root on a bare Debian 12 machine.
BUILD   ?= build
JOBS    ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: demo test deps build

deps:
	@bash tools/deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/seatsim run cases/cami-sled.yaml -o out/cami-sled

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
