# cadolp - off-line programming and emulation for robot press-brake cells.
#   make            build cadolp, nx100emu and the tests (build/)
#   make test       run every test, plain and under ASan+UBSan (build/san/)
#   make bench      print benchmark figures ("bench: NAME VALUE UNIT")
#   make mutate     the mutation score of the plain suite (tests/mutants.txt;
#                   slow, not part of make test; QUICK=1 runs each aimed test first)
#   make fuzz       build libFuzzer targets (clang) into build/fuzz/
#   make clean
-include config.mk

BUILD ?= build
CC    ?= cc
WARN   = -Wall -Wextra -Wpedantic -Wshadow -Wundef -Wwrite-strings -Wstrict-prototypes \
         -Wmissing-prototypes -Wold-style-definition -Wdouble-promotion -Wformat=2 -Wvla
OPT   ?= -O2 -g
# CI (CI=true in its environment) treats warnings as errors.
ifeq ($(CI),true)
WERROR ?= 1
endif
ifeq ($(WERROR),1)
WARN  += -Werror
endif
ifeq ($(SAN),1)
OPT    = -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif
CFLAGS   += -std=c11 $(OPT) $(WARN)
CPPFLAGS += -D_POSIX_C_SOURCE=200809L -Iinclude -Iemu -I$(BUILD)/gen -MMD -MP
SANFLAGS = -fsanitize=address,undefined
LDFLAGS  += $(if $(filter 1,$(SAN)),$(SANFLAGS))
LDLIBS   += -lm
Q = @
ifeq ($(V),1)
Q =
endif

LIB_SRC  := $(filter-out src/main_%.c,$(wildcard src/*.c))
EMU_SRC  := $(filter-out emu/main_%.c,$(wildcard emu/*.c))
TEST_SRC := $(wildcard tests/test_*.c)
BENCH_SRC:= $(wildcard tests/bench_*.c)
TOOL_SRC := $(wildcard tests/tool_*.c)
FUZZ_SRC := $(wildcard tests/fuzz_*.c)

LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
EMU_OBJ  := $(EMU_SRC:%.c=$(BUILD)/%.o)
LIBCAD   := $(BUILD)/libcadolp.a
LIBEMU   := $(BUILD)/libemu.a
PROGS    := $(if $(wildcard src/main_gen.c),$(BUILD)/cadolp) $(if $(wildcard emu/main_emu.c),$(BUILD)/nx100emu) \
            $(if $(wildcard emu/main_press.c),$(BUILD)/pressbrake)
TESTS    := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
BENCHES  := $(BENCH_SRC:tests/%.c=$(BUILD)/tests/%)
TOOLS    := $(TOOL_SRC:tests/%.c=$(BUILD)/tests/%)
REPLAYS  := $(patsubst tests/fuzz_%.c,$(BUILD)/tests/replay_%,$(filter-out tests/fuzz_replay.c,$(FUZZ_SRC)))

.SECONDARY:
.PHONY: all test test-plain test-san bench fuzz clean check-globals lint
all: $(PROGS) $(TESTS) $(BENCHES) $(TOOLS) $(REPLAYS)

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(LIBCAD): $(LIB_OBJ)
	$(Q)rm -f $@ && ar rcs $@ $^
$(LIBEMU): $(EMU_OBJ)
	$(Q)rm -f $@ && ar rcs $@ $^

$(BUILD)/cadolp: $(BUILD)/src/main_gen.o $(LIBEMU) $(LIBCAD)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/nx100emu: $(BUILD)/emu/main_emu.o $(LIBEMU) $(LIBCAD)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/pressbrake: $(BUILD)/emu/main_press.o $(LIBEMU) $(LIBCAD)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)
# A fuzz target linked with the replay driver instead of libFuzzer.
$(BUILD)/tests/replay_%: $(BUILD)/tests/fuzz_%.o $(BUILD)/tests/fuzz_replay.o $(LIBEMU) $(LIBCAD)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/tests/%: $(BUILD)/tests/%.o $(LIBEMU) $(LIBCAD)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# The suite: every test program and tests/*.sh, closing with "N passed, N failed".
test-plain: all
	$(Q)sh tests/run.sh $(BUILD)

test-san:
	$(Q)$(MAKE) --no-print-directory BUILD=build/san SAN=1 all
	$(Q)ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 sh tests/run.sh build/san

test: check-globals lint
	$(Q)$(MAKE) --no-print-directory all
	$(Q)$(MAKE) --no-print-directory BUILD=build/san SAN=1 all
	$(Q)ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 sh tests/run.sh $(BUILD) build/san

bench: all
	$(Q)for b in $(BENCHES); do $$b || exit 1; done
	$(Q)for b in tests/bench_*.sh; do [ -f "$$b" ] && { sh $$b $(BUILD) || exit 1; }; done; true

# No mutable state outside main_*.c (STYLE 2.4): no object in .data or .bss
# (pointer tables that are const land in .data.rel.ro and are fine).
check-globals: all
	$(Q)bad=$$(for o in $(LIB_OBJ) $(EMU_OBJ); do objdump -t $$o | \
	  awk -v o=$$o '$$3 == "O" && ($$4 == ".data" || $$4 == ".bss" || $$4 ~ /^\.(data|bss)\./ && $$4 !~ /rel\.ro/) {print o": "$$NF}'; done); \
	if [ -n "$$bad" ]; then echo "$$bad"; echo "check-globals: mutable globals found"; exit 1; fi; \
	echo "check-globals: ok"

# Every header compiles on its own (includes what it uses).
lint:
	@mkdir -p $(BUILD)/lint
	$(Q)for h in include/*.h emu/*.h; do \
	  printf '#include "%s"\n' $$(basename $$h) > $(BUILD)/lint/h.c; \
	  $(CC) $(filter-out -MMD -MP,$(CPPFLAGS)) $(CFLAGS) -fsyntax-only $(BUILD)/lint/h.c || { echo "lint: $$h"; exit 1; }; \
	done; echo "lint: headers ok"

fuzz:
	@mkdir -p $(BUILD)/fuzz
	$(Q)for f in $(filter-out tests/fuzz_replay.c,$(FUZZ_SRC)); do n=$$(basename $$f .c); \
	  clang -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L -Iinclude -Iemu \
	    $$f $(LIB_SRC) $(EMU_SRC) -lm -o $(BUILD)/fuzz/$$n || exit 1; done

# Each mutant of tests/mutants.txt on a scratch copy of the tree, against
# the plain suite: "bench: mutation_score N %" and the survivors.
mutate:
	$(Q)python3 tests/mutate.py $(if $(QUICK),--quick) $(foreach m,$(ONLY),--only $(m))
.PHONY: mutate

clean:
	rm -rf build

-include $(LIB_OBJ:.o=.d) $(EMU_OBJ:.o=.d) $(TESTS:=.d) $(BENCHES:=.d) $(TOOLS:=.d) $(FUZZ_SRC:tests/%.c=$(BUILD)/tests/%.d) $(BUILD)/src/main_gen.d $(BUILD)/emu/main_emu.d

# The main job on the sample cell: generate, emulate, report, SVG.
DEMO ?= samples/paper
demo: all
	$(Q)mkdir -p $(BUILD)/demo
	$(Q)$(BUILD)/cadolp -o $(BUILD)/demo/job.jbi < $(DEMO)/frames.json
	$(Q)$(BUILD)/nx100emu --trace $(BUILD)/demo/trace.csv \
	    --svg $(BUILD)/demo/path.svg $(BUILD)/demo/job.jbi
	$(Q)echo "nx100emu: wrote $(BUILD)/demo/trace.csv and $(BUILD)/demo/path.svg"
.PHONY: demo
