# hal/hal.mk — the HAL's own test builds.
#   make hal-asan      the HAL unit tests (tests/test_hal_*.c) under ASan + UBSan
#                      (run by tests/sh/vcan_asan.sh inside `make test`)
SAN_FLAGS      := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
HAL_TESTS      := $(filter $(BUILD)/tests/test_hal_%,$(TEST_BIN))
HAL_ASAN_TESTS := $(HAL_TESTS:$(BUILD)/tests/%=$(BUILD)/asan/%)

.PHONY: hal-asan
test-unit: $(HAL_ASAN_TESTS)

# the HAL needs only libc and SocketCAN: its tests link hal/*.c and nothing else
$(BUILD)/asan/test_hal_%: tests/test_hal_%.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -g -O1 -D_DEFAULT_SOURCE -I. $(SAN_FLAGS) $< $(HAL_SRC) $(LDLIBS) -o $@

hal-asan: $(HAL_ASAN_TESTS)
	@BUILD=$(BUILD) sh tests/sh/vcan_asan.sh
