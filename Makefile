# libwheelset - GNU Makefile
#   make           static libwheelset.a and shared libwheelset.so.1
#   make demo      build and run the hunting analysis of a standard wheelset
#   make check     build and run the whole test suite (installs cmocka if needed)
#   make clean
# Override CC (e.g. CC=clang) and CFLAGS_EXTRA as usual.

CC      ?= cc
AR      ?= ar
BUILD   := build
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

.PHONY: all demo check clean
all: $(STATIC) $(BUILD)/$(SONAME)

$(BUILD)/obj/%.o: src/%.c include/wheelset.h src/internal.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	$(AR) rcs $@ $^

$(SHARED): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--no-undefined -o $@ $^ -lm

$(BUILD)/$(SONAME): $(SHARED)
	ln -sf libwheelset.so.$(VERSION) $@
	ln -sf $(SONAME) $(BUILD)/libwheelset.so

$(BUILD)/examples/%: examples/%.c $(STATIC) include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CFLAGS) $< $(STATIC) -lm -o $@

demo: $(DEMO)
	./$(DEMO)

$(BUILD)/tests/oracle/%.o: tests/oracle/%.c tests/oracle/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(TEST_CFLAGS) -c $< -o $@

$(BUILD)/tests/%: tests/%.c $(STATIC) $(ORACLE_OBJ) tests/assert_close.h include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(TEST_CFLAGS) $< $(ORACLE_OBJ) $(STATIC) -lcmocka -lm -o $@

check:
	@sh tests/ensure-cmocka.sh "$(CC)"
	@$(MAKE) --no-print-directory all $(TEST_BIN)
	@sh tests/run.sh $(TEST_BIN)

clean:
	rm -rf $(BUILD)
