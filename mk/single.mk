# mk/single.mk - the stb-style single header (issue 13).
#   make single-header        write single/wheelset.h (committed) from
#                             include/wheelset.h and src/ (scripts/single-header.sh
#                             on the amalgamation of scripts/amalgamate.sh)
#   make check-single-header  regenerate it into $(BUILD)/single, compare with
#                             the committed one, and build/run tests/single/probe.c
#                             on it (tests/single/check.sh; part of `make check`)
#   make check-single-header-current  only the comparison (make check; the
#                             builds are in make check-all)
.PHONY: single-header check-single-header check-single-header-current
SINGLE_DEPS := scripts/single-header.sh scripts/amalgamate.sh $(LIB_SRC) $(LIB_HDR) include/wheelset.h

$(BUILD)/single/wheelset.h: $(SINGLE_DEPS)
	@mkdir -p $(BUILD)/single/amalg
	@sh scripts/amalgamate.sh src $(BUILD)/single/amalg/wheelset.c >/dev/null
	@sh scripts/single-header.sh include/wheelset.h $(BUILD)/single/amalg/wheelset.c $@ >/dev/null

single-header: $(BUILD)/single/wheelset.h
	@mkdir -p single
	@cp $(BUILD)/single/wheelset.h single/wheelset.h
	@echo "single-header: wrote single/wheelset.h ($$(wc -l < single/wheelset.h | tr -d ' ') lines)"

check-single-header: $(BUILD)/single/wheelset.h $(STATIC)
	@CC="$(CC)" CXX="$(CXX)" BUILD="$(BUILD)" sh tests/single/check.sh

check-single-header-current: $(BUILD)/single/wheelset.h
	@if cmp -s $(BUILD)/single/wheelset.h single/wheelset.h; then \
	    echo "check-single-header-current: single/wheelset.h is what make single-header writes"; \
	else echo "check-single-header-current: FAILED: single/wheelset.h is stale (run make single-header and commit it)" >&2; \
	    diff -u single/wheelset.h $(BUILD)/single/wheelset.h | head -20 >&2; exit 1; fi

CHECK_EXTRA += check-single-header-current
CHECK_ALL_EXTRA += check-single-header
