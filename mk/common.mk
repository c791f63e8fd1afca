# common.mk - rules shared by all fragments.
# Keep the oracle objects: they are intermediate files of several test links,
# and make would otherwise delete them between two links.
.SECONDARY: $(ORACLE_OBJ)
