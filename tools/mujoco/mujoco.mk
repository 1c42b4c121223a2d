# tools/mujoco/mujoco.mk — `make bench-mujoco` (issue 14): the landing core's
# microseconds per step side by side with MuJoCo's on a planar model of the
# same size (tools/mujoco/gymnast_planar.xml: 7 segments, wobbling masses,
# 3 mat columns of 2 layers, 3 foot contacts, nv = 23, RK4 at 0.5 ms), both
# timed in one run (tools/mujoco/bench_mujoco.c; docs/PERFORMANCE.md).
# MuJoCo is a test tool here, never a product dependency: this target alone
# installs Debian's libmujoco-dev (tools/deps.sh mujoco) and links it;
# nothing else in the build or `make test` uses it.
MJ_DIR := $(BUILD)/mujoco
.PHONY: bench-mujoco
bench-mujoco:
	@sh tools/deps.sh mujoco
	@$(MAKE) --no-print-directory $(MJ_DIR)/bench_mujoco
	@$(MJ_DIR)/bench_mujoco tools/mujoco/gymnast_planar.xml $(MJ_ROUNDS)
$(MJ_DIR)/core_steps_q.o: tools/mujoco/core_steps.c $(wildcard core/*.h host/model/*.h) hal/clock.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -I. -c $< -o $@
$(MJ_DIR)/core_steps_d.o: tools/mujoco/core_steps.c $(wildcard core/*.h host/model/*.h) hal/clock.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -DLM_REAL_DOUBLE -I. -c $< -o $@
$(MJ_DIR)/bench_mujoco: tools/mujoco/bench_mujoco.c $(MJ_DIR)/core_steps_q.o $(MJ_DIR)/core_steps_d.o $(LIBS_MODEL) $(LIB_HAL)
	$(CC) $(CFLAGS_BASE) -I. tools/mujoco/bench_mujoco.c $(MJ_DIR)/core_steps_q.o $(MJ_DIR)/core_steps_d.o \
	    $(LIBS_MODEL) $(LIB_HAL) -lmujoco $(LDLIBS) -o $@
