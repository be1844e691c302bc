# pendular — build, test and benchmark.  Every target is one word:
#   make            build/libpendular.a, build/pendular (CLI), build/pendulard
#   make run        build and start the daemon on 127.0.0.1:8080
#   make test       install missing Debian packages (when root), build, run all tests
#   make bench      accuracy-vs-time table      make bench-http   wrk against the daemon
#   make table      regenerate lib/yl_table.bin (the young-laplace-table model's data)
#   make bounds     regenerate lib/auto_bounds.c (error bounds per model and region)
#   make autorefs   regenerate tests/data/auto_refs.csv (test_auto's young-laplace references)
#   make asan       the test suite under ASan+UBSan   make leakcheck   valgrind
#                   (TESTS="test_scene ..." : only those tests, for make test too)
#   make fuzz       libFuzzer targets for a bounded time   make lint   cppcheck
CC      ?= cc
OPT     ?= -O2
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
           -Wpointer-arith -Wcast-qual -Wformat=2 -Wundef -Wdouble-promotion
ifeq ($(CI),true)
WARN    += -Werror
endif
CFLAGS  ?= $(OPT) -g
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(EXTRA_CFLAGS)
CPPFLAGS += -Ilib -Iserver
LDFLAGS += $(EXTRA_LDFLAGS)
B       ?= build

LIB_SRC    := $(wildcard lib/*.c)
LIB_OBJ    := $(LIB_SRC:%.c=$(B)/obj/%.o)
# The young-laplace-table model's data (lib/yl_table.bin, written by `make
# table`) is embedded as a C array by server/embed.sh: the library needs no
# file at run time.  The generator links an empty table instead.
LIB_OBJ    += $(B)/obj/$(B)/gen/yl_table_data.o
SRV_SRC    := $(filter-out server/main.c,$(wildcard server/*.c))
SRV_OBJ    := $(SRV_SRC:%.c=$(B)/obj/%.o)
# The daemon embeds api/openapi.json (server/embed.sh writes the C array).
SRV_OBJ    += $(B)/obj/$(B)/gen/openapi_spec.o
# ... and the web page of GET / (server/page/index.html).
SRV_OBJ    += $(B)/obj/$(B)/gen/page_html.o
TEST_SRC   := $(wildcard tests/test_*.c)
TEST_BIN   := $(TEST_SRC:tests/%.c=$(B)/tests/%)
# Shell-script tests (e.g. the fuzz smoke), run by run_tests.sh after the binaries.
TEST_SH    := $(wildcard tests/test_*.sh)
BENCH_SRC  := $(wildcard tests/bench/*.c)
BENCH_BIN  := $(BENCH_SRC:tests/bench/%.c=$(B)/bench/%)
SRV_LIBS   := -lmicrohttpd -ljansson -lsqlite3 -lz -lpthread
TEST_LIBS  := -lcmocka -lcurl $(SRV_LIBS)

.PHONY: test-browser shared man install uninstall all lib cli server tests test table bounds autorefs run bench bench-http asan leakcheck fuzz fuzz-smoke lint clean deps
all: lib cli server

lib: $(B)/libpendular.a shared
cli: $(B)/pendular
server: $(B)/pendulard
tests: $(TEST_BIN)

$(B)/obj/%.o: %.c $(wildcard lib/*.h server/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(B)/libpendular.a: $(LIB_OBJ)
	@mkdir -p $(B)
	rm -f $@ && ar rcs $@ $^

SRV_LIB    := $(if $(SRV_OBJ),$(B)/libpendulard.a)
$(B)/libpendulard.a: $(SRV_OBJ)
	@mkdir -p $(B)
	rm -f $@ && ar rcs $@ $^

# The CLI reads JSON with the daemon's reader (server/input.c).
$(B)/pendular: $(B)/obj/lib/cli/main.o $(SRV_LIB) $(B)/libpendular.a
	$(CC) $(CFLAGS) $^ -o $@ $(LDFLAGS) -ljansson -lm

$(B)/gen/openapi_spec.c: api/openapi.json server/embed.sh
	@mkdir -p $(dir $@)
	sh server/embed.sh api/openapi.json pd_openapi_json > $@

$(B)/gen/page_html.c: server/page/index.html server/embed.sh
	@mkdir -p $(dir $@)
	sh server/embed.sh server/page/index.html pd_page_html > $@

$(B)/gen/yl_table_data.c: lib/yl_table.bin server/embed.sh
	@mkdir -p $(dir $@)
	sh server/embed.sh lib/yl_table.bin pendular_yl_table > $@

$(B)/gen/yl_table_none.c: server/embed.sh
	@mkdir -p $(dir $@)
	sh server/embed.sh /dev/null pendular_yl_table > $@

$(B)/tools/gen_yl_table: tools/gen_yl_table.c $(filter-out %/yl_table_data.o,$(LIB_OBJ)) $(B)/obj/$(B)/gen/yl_table_none.o
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $^ -o $@ $(LDFLAGS) -ljansson -lpthread -lm

# Regenerate lib/auto_bounds.c: every model's error bounds per region, from
# fresh random cases against young-laplace (a few minutes).
bounds: $(B)/bench/bounds
	./$(B)/bench/bounds lib/auto_bounds.c 12000 1

# Regenerate tests/data/auto_refs.csv: young-laplace on 10^4 fresh random
# cases (seed 3), the references of test_auto (about 10 minutes on 2 cores).
autorefs: $(B)/bench/bounds
	./$(B)/bench/bounds - 10000 3 tests/data/auto_refs.csv

# Regenerate lib/yl_table.bin from the young-laplace model (minutes).
table: $(B)/tools/gen_yl_table
	./$(B)/tools/gen_yl_table lib/yl_table.bin

$(B)/pendulard: $(B)/obj/server/main.o $(SRV_LIB) $(B)/libpendular.a
	$(CC) $(CFLAGS) $^ -o $@ $(LDFLAGS) $(SRV_LIBS) -lm

$(B)/tests/%: tests/%.c $(wildcard tests/*.h) $(SRV_LIB) $(B)/libpendular.a
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $< $(SRV_LIB) $(B)/libpendular.a -o $@ $(LDFLAGS) $(TEST_LIBS) -lm

$(B)/bench/%: tests/bench/%.c tests/datafile.h tests/autocases.h tests/bench/benchutil.h $(B)/libpendular.a
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $< $(B)/libpendular.a -o $@ $(LDFLAGS) -ljansson -lpthread -lm

deps:
	@sh tests/deps.sh

# Each test binary runs from the repo root (tests read tests/data and api/).
# TESTS="test_scene test_scene_json" runs only those (make test, make asan).
TEST_RUN   := $(if $(TESTS),$(addprefix $(B)/tests/,$(filter-out %.sh,$(TESTS))),$(TEST_BIN))
TEST_RUN_SH := $(if $(TESTS),$(addprefix tests/,$(filter %.sh,$(TESTS))),$(TEST_SH))
test: deps
	@$(MAKE) --no-print-directory all $(TEST_RUN)
	@sh tests/run_tests.sh $(B) $(TEST_RUN) $(TEST_RUN_SH)

# The web page in headless Chromium (also part of make test).
test-browser: deps
	@$(MAKE) --no-print-directory server
	@PENDULAR_BUILD=$(B) sh tests/test_browser.sh

run: deps
	@$(MAKE) --no-print-directory server
	./$(B)/pendulard $(ARGS)

bench: deps
	@$(MAKE) --no-print-directory $(BENCH_BIN) cli server
	@sh tests/bench/run_bench.sh $(B)

bench-http: deps
	@$(MAKE) --no-print-directory server
	@sh tests/bench/run_bench_http.sh $(B)

# clang's -Wdouble-promotion, unlike gcc's, fires on the float constants NAN
# and INFINITY (always exact); gcc checks the same code in the normal build.
SAN_CFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
              -Wno-double-promotion
# Under asan any sanitizer report (leaks included) ends the program with exit
# code 99, which no test expects: tests, the CLI and the daemon they spawn
# inherit these.  Override by setting ASAN_OPTIONS / UBSAN_OPTIONS yourself.
ASAN_OPTIONS  ?= detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=99:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1
UBSAN_OPTIONS ?= halt_on_error=1:print_stacktrace=1:exitcode=99
asan: deps
	@ASAN_OPTIONS="$(ASAN_OPTIONS)" UBSAN_OPTIONS="$(UBSAN_OPTIONS)" \
	  $(MAKE) --no-print-directory B=build/asan CC=clang OPT=-O1 \
	  EXTRA_CFLAGS="$(SAN_CFLAGS)" EXTRA_LDFLAGS="-fsanitize=address,undefined" test

leakcheck: deps all tests
	@sh tests/leakcheck.sh $(B)

fuzz: deps
	@sh tests/fuzz/run_fuzz.sh $(B) $(or $(FUZZ_SECONDS),60)

fuzz-smoke: deps
	@sh tests/fuzz/run_fuzz.sh $(B) 5

lint:
	cppcheck --enable=warning,performance,portability --error-exitcode=1 --inline-suppr -q -Ilib -Iserver lib server

clean:
	rm -rf $(B)

# ------------------------------------------------------------ installation
#   make install PREFIX=/usr/local DESTDIR=   the libraries (shared, with the
#   soname libpendular.so.MAJOR, exporting only pendular_*; static, built with
#   -fPIC so it links into plugins), lib/pendular.h, pendular.pc, the two
#   binaries, their man pages (help2man, from their --help) and an example
#   systemd unit.  Link with `pkg-config --cflags --libs pendular` (-lpendular -lm;
#   the scene reader lib/scene_json.c needs jansson: the shared library links
#   it, a static link adds `pkg-config --static`'s -ljansson).
VERSION    := $(shell sed -n 's/^\#define PENDULAR_VERSION "\(.*\)"/\1/p' lib/pendular.h)
SOMAJOR    := $(firstword $(subst ., ,$(VERSION)))
PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
MANDIR     ?= $(PREFIX)/share/man
DOCDIR     ?= $(PREFIX)/share/doc/pendular
SO_NAME    := libpendular.so.$(SOMAJOR)
SO_FILE    := libpendular.so.$(VERSION)
INSTALL    ?= install

# (rebuilt when the Makefile changes, so that objects from before -fPIC go)
$(LIB_OBJ): CFLAGS += -fPIC
$(LIB_OBJ): Makefile

$(B)/$(SO_FILE): $(LIB_OBJ) dist/libpendular.map
	$(CC) -shared -Wl,-soname,$(SO_NAME) -Wl,--version-script=dist/libpendular.map \
	  $(CFLAGS) $(LIB_OBJ) -o $@ $(LDFLAGS) -ljansson -lm
	ln -sf $(SO_FILE) $(B)/$(SO_NAME)
	ln -sf $(SO_NAME) $(B)/libpendular.so

$(B)/pendular.pc: dist/pendular.pc.in lib/pendular.h
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	    -e 's|@VERSION@|$(VERSION)|' $< > $@

$(B)/pendulard.service: dist/pendulard.service
	sed -e 's|@BINDIR@|$(BINDIR)|' $< > $@

# Man pages from the binaries' own --help (one text for both).
$(B)/man/pendular.1: $(B)/pendular
	@mkdir -p $(dir $@)
	help2man -N --no-discard-stderr --version-string=$(VERSION) -s 1 \
	  -n "capillary liquid-bridge forces between two spheres" -o $@ ./$<
$(B)/man/pendulard.8: $(B)/pendulard
	@mkdir -p $(dir $@)
	help2man -N --no-discard-stderr --version-string=$(VERSION) -s 8 \
	  -n "HTTP JSON daemon for capillary liquid-bridge forces" -o $@ ./$<

shared: $(B)/$(SO_FILE)
man: $(B)/man/pendular.1 $(B)/man/pendulard.8

install: all shared man $(B)/pendular.pc $(B)/pendulard.service
	$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCLUDEDIR) \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man8 $(DESTDIR)$(DOCDIR)
	$(INSTALL) -m 755 $(B)/pendular $(B)/pendulard $(DESTDIR)$(BINDIR)/
	$(INSTALL) -m 755 $(B)/$(SO_FILE) $(DESTDIR)$(LIBDIR)/
	ln -sf $(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SO_NAME)
	ln -sf $(SO_NAME) $(DESTDIR)$(LIBDIR)/libpendular.so
	$(INSTALL) -m 644 $(B)/libpendular.a $(DESTDIR)$(LIBDIR)/
	$(INSTALL) -m 644 lib/pendular.h lib/pendular_scene.h $(DESTDIR)$(INCLUDEDIR)/
	$(INSTALL) -m 644 $(B)/pendular.pc $(DESTDIR)$(LIBDIR)/pkgconfig/
	$(INSTALL) -m 644 $(B)/man/pendular.1 $(DESTDIR)$(MANDIR)/man1/
	$(INSTALL) -m 644 $(B)/man/pendulard.8 $(DESTDIR)$(MANDIR)/man8/
	$(INSTALL) -m 644 $(B)/pendulard.service $(DESTDIR)$(DOCDIR)/

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/pendular $(DESTDIR)$(BINDIR)/pendulard \
	  $(DESTDIR)$(LIBDIR)/$(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SO_NAME) $(DESTDIR)$(LIBDIR)/libpendular.so \
	  $(DESTDIR)$(LIBDIR)/libpendular.a $(DESTDIR)$(INCLUDEDIR)/pendular.h $(DESTDIR)$(INCLUDEDIR)/pendular_scene.h \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/pendular.pc $(DESTDIR)$(MANDIR)/man1/pendular.1 \
	  $(DESTDIR)$(MANDIR)/man8/pendulard.8 $(DESTDIR)$(DOCDIR)/pendulard.service
