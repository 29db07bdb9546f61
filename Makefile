# The two commands of the README's quick start:
#   make run    set up, build, and run the main job
#   make test   set up, build, and run every test
# Both install missing Debian packages first (scripts/debian-packages.txt).

BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= 2
LAMRUN := $(BUILD_DIR)/tools/lamrun/lamrun

.PHONY: all deps configure build run test fuzz clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: the salad of thesis 2.4.3 in the ODE simulation, leaving its report, trace and
# plots in lam-out/.
run: build
	$(LAMRUN) examples/salad.act

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# libFuzzer targets for the .act parser, the recording reader, the ADT reader and the instruction
# grammar (clang); see docs/dsl.md, docs/learning.md, docs/adt.md, docs/compilation.md.
fuzz: deps
	@cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLAM_FUZZ=ON > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target act_fuzzer recording_fuzzer adt_fuzzer instruction_fuzzer

clean:
	rm -rf $(BUILD_DIR) build-fuzz
