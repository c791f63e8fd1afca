# mk/integrators.mk - integrator checks that need more than one linkage.
#
#   make check-rhs-linkage   tests/integrators/rhs_linkage.c linked against the
#                            static library, and against the shared one as a
#                            PIE and as a non-PIE executable: the integrators
#                            recognise their built-in right-hand sides (issue
#                            11 item 6) whatever address the application took
#                            (in make check; the shared variants only in
#                            ordinary builds, as for check-install)

RHS_LINK := $(BUILD)/tests/integrators
.PHONY: check-rhs-linkage
CHECK_EXTRA += check-rhs-linkage

$(RHS_LINK)/rhs_linkage-static: tests/integrators/rhs_linkage.c $(STATIC) include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CFLAGS) $< $(STATIC) -lm $(LDFLAGS_EXTRA) -o $@

$(RHS_LINK)/rhs_linkage-shared-pie: tests/integrators/rhs_linkage.c $(BUILD)/$(SONAME) include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CFLAGS) -fPIE -pie $< -L$(BUILD) -Wl,-rpath,$(abspath $(BUILD)) -lwheelset -lm -o $@

$(RHS_LINK)/rhs_linkage-shared-nopie: tests/integrators/rhs_linkage.c $(BUILD)/$(SONAME) include/wheelset.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CFLAGS) -fno-PIE -no-pie $< -L$(BUILD) -Wl,-rpath,$(abspath $(BUILD)) -lwheelset -lm -o $@

ifeq ($(strip $(CFLAGS_EXTRA)$(LDFLAGS_EXTRA)),)
RHS_LINK_BIN := $(addprefix $(RHS_LINK)/rhs_linkage-,static shared-pie shared-nopie)
else
RHS_LINK_BIN := $(RHS_LINK)/rhs_linkage-static
endif

check-rhs-linkage: $(RHS_LINK_BIN)
	@for b in $(RHS_LINK_BIN); do $$b $${b##*/rhs_linkage-} || exit 1; done
