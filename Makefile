# libwheelset - GNU Makefile
#   make           static libwheelset.a and shared libwheelset.so.1
#   make demo      build and run the hunting analysis of a standard wheelset
#   make check     build and run the whole test suite (installs cmocka if needed)
#   make clean
# Knobs: CC (e.g. CC=clang), BUILD (output directory, default build),
# CFLAGS_EXTRA (added to every compile), LDFLAGS_EXTRA (added to every link),
# TEST_LDLIBS (extra libraries for the test programs; target-specific
# values are fine, e.g. $(BUILD)/tests/test_threads: TEST_LDLIBS = -pthread).

CC      ?= cc
AR      ?= ar
BUILD   ?= build
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
CSTD    := -std=c99
# -ffp-contract=off: the same results on every compiler and target; never -ffast-math.
OPT     := -O2 -g -ffp-contract=off
CFLAGS  := $(CSTD) $(OPT) $(WARN) -fPIC -fvisibility=hidden $(CFLAGS_EXTRA)
CPPFLAGS := -Iinclude

SOVERSION := 1
VERSION   := 1.0.0

LIB_SRC := $(wildcard src/*.c)
LIB_OBJ := $(patsubst src/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
STATIC  := $(BUILD)/libwheelset.a
SHARED  := $(BUILD)/libwheelset.so.$(VERSION)
SONAME  := libwheelset.so.$(SOVERSION)

TEST_SRC    := $(wildcard tests/test_*.c)
TEST_BIN    := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
ORACLE_SRC  := $(wildcard tests/oracle/*.c)
ORACLE_OBJ  := $(patsubst tests/oracle/%.c,$(BUILD)/tests/oracle/%.o,$(ORACLE_SRC))
TEST_CFLAGS := $(CSTD) -O2 -g -ffp-contract=off $(WARN) $(CFLAGS_EXTRA)

DEMO := $(BUILD)/examples/demo

.PHONY: all demo check check-header clean
all: $(STATIC) $(BUILD)/$(SONAME)

$(BUILD)/obj/%.o: src/%.c include/wheelset.h src/internal.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	$(AR) rcs $@ $^

$(SHARED): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--no-undefined $(LDFLAGS_EXTRA) -o $@ $^ -lm

$(BUILD)/$(SONAME): $(SHARED)
	ln -sf libwheelset.so.$(VERSION) $@
	ln -sf $(SONAME) $(BUILD)/libwheelset.so

$(BUILD)/examples/%: examples/%.c $(STATIC) include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CFLAGS) $< $(STATIC) -lm $(LDFLAGS_EXTRA) -o $@

demo: $(DEMO)
	./$(DEMO)

$(BUILD)/tests/oracle/%.o: tests/oracle/%.c tests/oracle/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(TEST_CFLAGS) -c $< -o $@

$(BUILD)/tests/%: tests/%.c $(STATIC) $(ORACLE_OBJ) tests/assert_close.h include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(TEST_CFLAGS) $< $(ORACLE_OBJ) $(STATIC) -lcmocka -lm $(TEST_LDLIBS) $(LDFLAGS_EXTRA) -o $@

# The header alone compiles as C89, C99, C11 and, when a C++ compiler is
# present, as C++98 and C++17, all with -Wall -Wextra -pedantic -Werror.
CXX ?= c++
HDR_FLAGS := -Iinclude -Wall -Wextra -pedantic -Werror -fsyntax-only
check-header:
	@for std in c89 c99 c11; do \
	    printf '#include "wheelset.h"\nint wheelset_header_probe;\n' | \
	    $(CC) -std=$$std $(HDR_FLAGS) -x c - || exit 1; done
	@if command -v $(CXX) >/dev/null 2>&1; then for std in c++98 c++17; do \
	    printf '#include "wheelset.h"\nint wheelset_header_probe;\n' | \
	    $(CXX) -std=$$std $(HDR_FLAGS) -x c++ - || exit 1; done; \
	    else echo "check-header: no C++ compiler ($(CXX)), C++ skipped"; fi
	@echo "check-header: wheelset.h compiles alone as C89, C99, C11, C++98, C++17"

# Fragments in mk/*.mk add targets (packaging, reliability, ...); a fragment
# that wants a step in `make check` appends its target to CHECK_EXTRA, which
# runs before the test programs so that the suite's summary stays last.
CHECK_EXTRA :=
-include $(sort $(wildcard mk/*.mk))

check:
	@sh tests/ensure-cmocka.sh "$(CC)"
	@$(MAKE) --no-print-directory all check-header $(TEST_BIN)
	@$(if $(strip $(CHECK_EXTRA)),$(MAKE) --no-print-directory $(CHECK_EXTRA))
	@sh tests/run.sh $(TEST_BIN)

clean:
	rm -rf $(BUILD)
