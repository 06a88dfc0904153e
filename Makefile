# eggcontact: the short commands.
#
#   make demo      install missing Debian packages, build and run the demo
#   make host-demo the LIGGGHTS host: eggs settling in a box on 2 MPI ranks
#   make test      install missing Debian packages, build with CMake, run CTest
#   make bench     the benchmarks: every call's cost, scenes, the GP contact against
#                  the true depth, and the speed-accuracy trade against the alternatives
#                  (tables, build/*.csv and build/*.svg)
#   make host-bench  the LIGGGHTS host's scaling (a gas of 1e4, 1e5 eggs, a pack of 900; 1, 2 ranks; both contacts; demo and extreme shapes)
#   make study     the packing and biaxial study across K in the LIGGGHTS host (circles,
#                  K = 0, 0.3, 0.6, 0.9 at a/b = 1.5; 3000 eggs each on 2 ranks): table and
#                  charts in build/study (QUICK=1: 300 eggs to 5% strain, as CI runs it)
#   make energy    the energy checks DEM codes are verified by: binary collisions
#                  (GP and the depth, e = 1 and 0.5, two time steps) and the
#                  elastic gas in the LIGGGHTS host, by shape set (tables)
#   make lib       static and shared library with only a compiler, GSL and make
#   make examples  the C examples, against the plain-make library
#   make host      the LIGGGHTS host (liggghts-egg, egg-svg) without CMake
#   make install   PREFIX=/usr/local (DESTDIR is honoured)
#
# `make lib` is for codes that vendor src/ and include/ into a plain-make
# build: it needs no CMake.

PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
BINDIR ?= $(PREFIX)/bin
DATADIR ?= $(PREFIX)/share
INCLUDEDIR ?= $(PREFIX)/include
BUILD ?= build
CMAKE_BUILD ?= $(BUILD)/cmake

CC ?= cc
CXX ?= c++
CFLAGS ?= -O2
CXXFLAGS ?= -O2
FFLAGS ?= -O2
# make's built-in FC is f77; the module is Fortran 2003
ifeq ($(origin FC),default)
FC := gfortran
endif
HAVE_FC := $(shell command -v $(FC) >/dev/null 2>&1 && echo yes)

# one source of the version: the header
VERSION_MAJOR := $(shell sed -n 's/^\#define EGG_VERSION_MAJOR *\([0-9]*\).*/\1/p' include/eggcontact.h)
VERSION_MINOR := $(shell sed -n 's/^\#define EGG_VERSION_MINOR *\([0-9]*\).*/\1/p' include/eggcontact.h)
VERSION_PATCH := $(shell sed -n 's/^\#define EGG_VERSION_PATCH *\([0-9]*\).*/\1/p' include/eggcontact.h)
VERSION := $(VERSION_MAJOR).$(VERSION_MINOR).$(VERSION_PATCH)

GSL_CFLAGS := $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS := $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas -lm)

# -fno-exceptions: no exception can cross the C edge; -fno-math-errno: the
# library never reads errno, so sqrt compiles to one instruction;
# -ffp-contract=off: no fused multiply-add, so every CPU (and both clones of
# the hot path, src/query.hpp) gives the same bits.
EGG_CXXFLAGS := -std=c++17 -fPIC -fvisibility=hidden -fvisibility-inlines-hidden -fno-exceptions -fno-rtti -ffp-contract=off \
                -fno-math-errno -Wall -Wextra -Iinclude $(GSL_CFLAGS)
# GCC notes that 32-byte vector arguments (the lock-step lanes, src/lanes.hpp,
# inlined inside the library) changed ABI in GCC 4.6: no interface of ours.
# GCC's SLP vectoriser can pair scalar products into a fused multiply-add in
# the x86-64-v3 clone despite -ffp-contract=off (CMakeLists.txt): off.
ifneq ($(shell $(CXX) --version 2>/dev/null | grep -c -i clang),1)
EGG_CXXFLAGS += -Wno-psabi -fno-tree-slp-vectorize
endif

# OpenMP: threads in egg_batch_contacts (make OPENMP= builds without)
OPENMP ?= -fopenmp
OPENMP_LIBS := $(if $(OPENMP),-lgomp)
EGG_CXXFLAGS += $(OPENMP)

SOURCES := $(wildcard src/*.cpp)
OBJECTS := $(patsubst src/%.cpp,$(BUILD)/obj/%.o,$(SOURCES))
MODDIR := $(BUILD)/mod
STATIC := $(BUILD)/lib/libeggcontact.a
SONAME := libeggcontact.so.$(VERSION_MAJOR)
SHARED := $(BUILD)/lib/libeggcontact.so.$(VERSION)
# the Fortran module in a library of its own when there is a compiler (the
# C library needs no Fortran runtime)
FORTRAN_OBJECT := $(BUILD)/obj/eggcontact_f.o
FORTRAN_STATIC := $(BUILD)/lib/libeggcontact_fortran.a
FORTRAN_SONAME := libeggcontact_fortran.so.$(VERSION_MAJOR)
FORTRAN_SHARED := $(BUILD)/lib/libeggcontact_fortran.so.$(VERSION)
ifeq ($(HAVE_FC),yes)
FORTRAN_LIBRARIES := $(FORTRAN_STATIC) $(FORTRAN_SHARED)
FORTRAN_EXAMPLES := $(BUILD)/examples/settle
endif

.PHONY: all lib examples host demo host-demo host-bench energy study test bench install clean deps sanitize fuzz
.DELETE_ON_ERROR:

all: lib

lib: $(STATIC) $(SHARED) $(FORTRAN_LIBRARIES)

$(BUILD)/obj/%.o: src/%.cpp $(wildcard src/*.hpp) include/eggcontact.h
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $(EGG_CXXFLAGS) -c $< -o $@

$(BUILD)/obj/eggcontact_f.o: fortran/eggcontact.f90
	@mkdir -p $(@D) $(MODDIR)
	$(FC) $(FFLAGS) -fPIC -J $(MODDIR) -c $< -o $@

$(STATIC): $(OBJECTS)
	@mkdir -p $(@D)
	rm -f $@
	ar rcs $@ $^

$(SHARED): $(OBJECTS)
	@mkdir -p $(@D)
	$(CXX) -shared -Wl,-soname,$(SONAME) -Wl,--exclude-libs,ALL -o $@ $^ $(GSL_LIBS) $(OPENMP_LIBS) -lm
	ln -sf libeggcontact.so.$(VERSION) $(BUILD)/lib/$(SONAME)
	ln -sf $(SONAME) $(BUILD)/lib/libeggcontact.so

$(FORTRAN_STATIC): $(FORTRAN_OBJECT)
	@mkdir -p $(@D)
	rm -f $@
	ar rcs $@ $^

$(FORTRAN_SHARED): $(FORTRAN_OBJECT) $(SHARED)
	@mkdir -p $(@D)
	$(FC) -shared -Wl,-soname,$(FORTRAN_SONAME) -o $@ $(FORTRAN_OBJECT) -L$(BUILD)/lib -leggcontact
	ln -sf libeggcontact_fortran.so.$(VERSION) $(BUILD)/lib/$(FORTRAN_SONAME)
	ln -sf $(FORTRAN_SONAME) $(BUILD)/lib/libeggcontact_fortran.so

# the examples, linked statically so that they run from the build tree
examples: $(BUILD)/examples/contact_demo $(BUILD)/examples/scene_demo $(FORTRAN_EXAMPLES)

$(BUILD)/examples/%: examples/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -Iinclude $< -o $@ $(STATIC) $(GSL_LIBS) $(OPENMP_LIBS) -lstdc++ -lm

# the module file comes with the library's objects (parallel builds wait for it)
$(BUILD)/examples/settle: examples/fortran/settle.f90 examples/fortran/pairforce.f $(FORTRAN_STATIC) $(STATIC)
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -I$(MODDIR) -J $(BUILD)/examples examples/fortran/pairforce.f examples/fortran/settle.f90 \
	    -o $@ $(FORTRAN_STATIC) $(STATIC) $(GSL_LIBS) $(OPENMP_LIBS) -lstdc++ -lm

# the LIGGGHTS host without CMake (make host): liggghts-egg and egg-svg,
# linked with the static library, against Debian's LIGGGHTS
MPICXX ?= mpicxx
LIGGGHTS_INCLUDE ?= /usr/include/liggghts
HOST_STYLES := liggghts/register.cpp liggghts/pair_egg.cpp liggghts/fix_egg_history.cpp liggghts/fix_nve_egg.cpp \
               liggghts/fix_wall_egg.cpp liggghts/fix_insert_egg.cpp liggghts/compute_egg.cpp
host: $(BUILD)/host/liggghts-egg $(BUILD)/host/egg-svg

$(BUILD)/host/liggghts-egg: liggghts/driver.cpp $(HOST_STYLES) $(wildcard liggghts/*.hpp) $(STATIC)
	@mkdir -p $(@D)
	$(MPICXX) -std=c++17 $(CXXFLAGS) -Wall -Wextra -DOMPI_SKIP_MPICXX -isystem $(LIGGGHTS_INCLUDE) -Iinclude -Iliggghts \
	    liggghts/driver.cpp $(HOST_STYLES) -o $@ $(STATIC) -lliggghts $(GSL_LIBS) $(OPENMP_LIBS) -lm

$(BUILD)/host/egg-svg: liggghts/egg_svg.cpp $(STATIC)
	@mkdir -p $(@D)
	$(CXX) -std=c++17 $(CXXFLAGS) -Wall -Wextra -Iinclude $< -o $@ $(STATIC) $(GSL_LIBS) $(OPENMP_LIBS) -lm

deps:
	@sh scripts/install-deps

# the main job: a few hundred eggs settled in a box, a summary and a picture
# (DEMO_ARGS="--n 2000 --K 0.95 --aspect 3 --seed 7 --threads 2" changes the scene)
DEMO_ARGS ?=
demo: deps
	@$(MAKE) --no-print-directory examples
	$(BUILD)/examples/scene_demo --svg $(BUILD)/scene.svg $(DEMO_ARGS)

# the LIGGGHTS host (liggghts/): the settling example on 2 MPI ranks
host-demo: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2 --target liggghts-egg egg-svg
	sh liggghts/host-demo $(CMAKE_BUILD)

# the host's scaling: steps per second for a gas of 1e4 and 1e5 eggs and a
# settled pack of 900, on 1 and 2 ranks, and the same number of circles with
# LIGGGHTS' own granular model
host-bench: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2 --target liggghts-egg
	sh liggghts/host-bench $(CMAKE_BUILD)

# binary collisions (bench/collisions.cpp) and the elastic gas (bench/gas-energy)
study: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2 --target liggghts-egg egg-svg
	scripts/study $(if $(QUICK),--quick) --build $(CMAKE_BUILD) --out $(BUILD)/study

energy: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2 --target egg_collisions liggghts-egg
	$(CMAKE_BUILD)/bench/egg_collisions
	sh bench/gas-energy $(CMAKE_BUILD)/liggghts/liggghts-egg $(CMAKE_BUILD)/gas-energy

test: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2
	ctest --test-dir $(CMAKE_BUILD) --output-on-failure -j 2

bench: deps
	cmake -S . -B $(CMAKE_BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD) -j 2 --target egg_bench egg_tradeoff
	$(CMAKE_BUILD)/bench/egg_bench --out $(BUILD)
	$(CMAKE_BUILD)/bench/egg_tradeoff --csv $(BUILD)/tradeoff.csv --svg $(BUILD)/tradeoff.svg

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer, and the
# threaded test under ThreadSanitizer (CI runs both).  The packaging tests
# (install, symbols, ABI) and the timing smoke test are for the plain build.
# (-fno-var-tracking-assignments: the instrumented deep-pair solves, flattened,
# exceed GCC's variable-tracking limit, which it notes and then drops anyway)
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -fno-var-tracking-assignments
# (the LIGGGHTS host is left out: LIGGGHTS and Open MPI are not instrumented
# and their own allocations at exit would read as leaks)
sanitize: deps
	cmake -S . -B $(BUILD)/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEGG_WITH_LIGGGHTS=OFF -DCMAKE_C_FLAGS="$(SAN_FLAGS)" \
	    -DCMAKE_CXX_FLAGS="$(SAN_FLAGS)" -DCMAKE_Fortran_FLAGS="$(SAN_FLAGS)" \
	    -DCMAKE_EXE_LINKER_FLAGS="$(SAN_FLAGS)" -DCMAKE_SHARED_LINKER_FLAGS="$(SAN_FLAGS)"
	cmake --build $(BUILD)/asan -j 2
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir $(BUILD)/asan \
	    --output-on-failure -j 2 -E "consumers|exported_symbols|abi_baseline|clones_same_bits|bench_quick|tradeoff_quick|verdict_sweep|host_"
	# (without OpenMP, whose runtime is not instrumented, and without the ifunc
	# clones: their resolver runs in the loader, before
	# ThreadSanitizer's runtime is up, and crashes instrumented)
	cmake -S . -B $(BUILD)/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEGG_WITH_FORTRAN=OFF -DEGG_WITH_OPENMP=OFF -DEGG_WITH_LIGGGHTS=OFF \
	    -DCMAKE_C_FLAGS="-fsanitize=thread" -DCMAKE_CXX_FLAGS="-fsanitize=thread -DEGG_NO_CLONES" \
	    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread"
	cmake --build $(BUILD)/tsan -j 2 --target test_solvers
	TSAN_OPTIONS=halt_on_error=1 ctest --test-dir $(BUILD)/tsan --output-on-failure -R test_solvers

# A bounded libFuzzer run (clang) over every public call, from the seed corpus
# in fuzz/corpus; new inputs go to a scratch directory, not into the repo.
FUZZ_SECONDS ?= 60
FUZZ_FLAGS := -O2 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
fuzz: deps
	@mkdir -p $(BUILD)/fuzz/obj $(BUILD)/fuzz/new
	for f in $(SOURCES); do clang++ -std=c++17 $(subst fuzzer,fuzzer-no-link,$(FUZZ_FLAGS)) -fno-exceptions -fno-rtti \
	    -ffp-contract=off -Iinclude $(GSL_CFLAGS) -c $$f -o $(BUILD)/fuzz/obj/$$(basename $$f .cpp).o || exit 1; done
	clang $(FUZZ_FLAGS) -Iinclude -c fuzz/fuzz_api.c -o $(BUILD)/fuzz/obj/fuzz_api.o
	clang++ $(FUZZ_FLAGS) $(BUILD)/fuzz/obj/*.o $(GSL_LIBS) -lm -o $(BUILD)/fuzz/fuzz_api
	@st=0; $(BUILD)/fuzz/fuzz_api -max_total_time=$(FUZZ_SECONDS) -timeout=10 -print_final_stats=1 \
	    -artifact_prefix=$(BUILD)/fuzz/ $(BUILD)/fuzz/new fuzz/corpus > $(BUILD)/fuzz/log 2>&1 || st=$$?; \
	    if [ $$st -ne 0 ]; then tail -n 40 $(BUILD)/fuzz/log; echo "fuzz: FAILED (exit $$st)"; exit 1; fi; \
	    grep -E "^Done|number_of_executed_units" $(BUILD)/fuzz/log; echo "fuzz: no crash, sanitizer report, hang or broken result"

# The same tree as CMake's install (a test compares them): the CMake package
# and the pkg-config file from the same templates, relocatable when LIBDIR
# and INCLUDEDIR are PREFIX's lib and include (the default), else with the
# absolute paths.
ifeq ($(LIBDIR)$(INCLUDEDIR),$(PREFIX)/lib$(PREFIX)/include)
PC_PREFIX := $${pcfiledir}/../..
PC_LIBDIR := $${prefix}/lib
PC_INCLUDEDIR := $${prefix}/include
CONFIG_UP := ../../..
CONFIG_LIBDIR := $${_egg_prefix}/lib
CONFIG_INCLUDEDIR := $${_egg_prefix}/include
else
PC_PREFIX := $(PREFIX)
PC_LIBDIR := $(LIBDIR)
PC_INCLUDEDIR := $(INCLUDEDIR)
CONFIG_UP := .
CONFIG_LIBDIR := $(LIBDIR)
CONFIG_INCLUDEDIR := $(INCLUDEDIR)
endif
CONFIG_OPENMP := $(if $(OPENMP_LIBS),;gomp)
# the LIGGGHTS host's programs too, where LIGGGHTS and MPI are (as CMake)
# (an MPI wrapper that cannot find mpi.h, as openmpi-bin without libopenmpi-dev, counts as none)
HAVE_LIGGGHTS := $(shell test -f $(LIGGGHTS_INCLUDE)/lammps.h && command -v $(MPICXX) >/dev/null 2>&1 && \
                   $(MPICXX) -E -x c++ -include mpi.h /dev/null >/dev/null 2>&1 && echo yes)
install: lib $(if $(HAVE_LIGGGHTS),host)
	install -d $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(LIBDIR)/cmake/eggcontact
	install -m 644 include/eggcontact.h $(DESTDIR)$(INCLUDEDIR)/
	if [ -f $(MODDIR)/eggcontact.mod ]; then install -m 644 $(MODDIR)/eggcontact.mod $(DESTDIR)$(INCLUDEDIR)/; fi
	install -d $(DESTDIR)$(DATADIR)/eggcontact/fortran
	install -m 644 fortran/eggcontact.f90 $(DESTDIR)$(DATADIR)/eggcontact/fortran/
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libeggcontact.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	for pc in eggcontact $(if $(FORTRAN_LIBRARIES),eggcontact-fortran); do \
	  sed -e 's|@PREFIX@|$(PC_PREFIX)|' -e 's|@LIBDIR@|$(PC_LIBDIR)|' -e 's|@INCLUDEDIR@|$(PC_INCLUDEDIR)|' \
	      -e 's|@VERSION@|$(VERSION)|' -e 's|@OPENMP_LIBS@|$(if $(OPENMP_LIBS), $(OPENMP_LIBS))|' $$pc.pc.in \
	      > $(DESTDIR)$(LIBDIR)/pkgconfig/$$pc.pc; done
ifeq ($(HAVE_FC),yes)
	install -m 644 $(FORTRAN_STATIC) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(FORTRAN_SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libeggcontact_fortran.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(FORTRAN_SONAME)
	ln -sf $(FORTRAN_SONAME) $(DESTDIR)$(LIBDIR)/libeggcontact_fortran.so
	# libeggcontact.so: a linker script, the C library and the Fortran one where needed
	sed -e 's|@EGG_VERSION_MAJOR@|$(VERSION_MAJOR)|g' cmake/libeggcontact.so.in > $(DESTDIR)$(LIBDIR)/libeggcontact.so
else
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libeggcontact.so
endif
	sed -e 's|@EGG_CONFIG_UP@|$(CONFIG_UP)|' -e 's|@EGG_CONFIG_LIBDIR@|$(CONFIG_LIBDIR)|' \
	    -e 's|@EGG_CONFIG_INCLUDEDIR@|$(CONFIG_INCLUDEDIR)|' -e 's|@EGG_CONFIG_OPENMP@|$(CONFIG_OPENMP)|' \
	    -e 's|@EGG_VERSION@|$(VERSION)|g' -e 's|@EGG_VERSION_MAJOR@|$(VERSION_MAJOR)|g' cmake/eggcontactConfig.cmake.in \
	    > $(DESTDIR)$(LIBDIR)/cmake/eggcontact/eggcontactConfig.cmake
	sed -e 's|@EGG_VERSION@|$(VERSION)|g' -e 's|@EGG_VERSION_MAJOR@|$(VERSION_MAJOR)|g' cmake/eggcontactConfigVersion.cmake.in \
	    > $(DESTDIR)$(LIBDIR)/cmake/eggcontact/eggcontactConfigVersion.cmake
	if [ -x $(BUILD)/host/liggghts-egg ]; then install -d $(DESTDIR)$(BINDIR) && \
	    install -m 755 $(BUILD)/host/liggghts-egg $(BUILD)/host/egg-svg $(DESTDIR)$(BINDIR)/; fi

clean:
	rm -rf $(BUILD)
