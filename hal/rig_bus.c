/*
 * rig_bus.c — the bus table (keep in step with data/can/landing-rig.dbc;
 * tests/test_hal_dbc.c checks it) and the table-driven codec.
 */
#include "rig_bus.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))
#define S16(name, start, scale, unit) { name, start, 16, 1, 1, scale, 0.0, unit }
#define U16(name, start, scale, unit) { name, start, 16, 1, 0, scale, 0.0, unit }
#define U8(name, start) { name, start, 8, 1, 0, 1.0, 0.0, "" }
#define BIT(name, start) { name, start, 1, 1, 0, 1.0, 0.0, "" }

static const rig_signal fp_force[] = {
    S16("Fx", 0, 0.5, "N"), S16("Fy", 16, 0.5, "N"), S16("Fz", 32, 0.5, "N"), U8("Seq", 48),
    BIT("Saturated", 56), BIT("Trigger", 57), BIT("Zeroing", 58),
};
static const rig_signal fp_moment[] = {
    S16("Mx", 0, 0.1, "N.m"), S16("My", 16, 0.1, "N.m"), S16("Mz", 32, 0.1, "N.m"), U8("Seq", 48),
    BIT("Saturated", 56), BIT("Trigger", 57), BIT("Zeroing", 58),
};
static const rig_signal emg_a[] = {
    S16("Gastrocnemius", 0, 1.0, "uV"), S16("TibialisAnterior", 16, 1.0, "uV"),
    S16("BicepsFemoris", 32, 1.0, "uV"), U8("Seq", 48), BIT("LeadOff", 56),
};
static const rig_signal emg_b[] = {
    S16("VastusLateralis", 0, 1.0, "uV"), S16("RectusFemoris", 16, 1.0, "uV"),
    S16("GluteusMaximus", 32, 1.0, "uV"), U8("Seq", 48), BIT("LeadOff", 56),
};
static const rig_signal td_body[] = {
    S16("ComVelVertical", 0, 0.001, "m/s"), S16("ComVelHorizontal", 16, 0.001, "m/s"),
    S16("TrunkAngle", 32, 0.01, "deg"), S16("TrunkAngularVelocity", 48, 0.1, "deg/s"),
};
static const rig_signal td_angles[] = {
    S16("ShoulderAngle", 0, 0.01, "deg"), S16("HipAngle", 16, 0.01, "deg"),
    S16("KneeAngle", 32, 0.01, "deg"), S16("AnkleAngle", 48, 0.01, "deg"),
};
static const rig_signal td_rates[] = {
    S16("ShoulderRate", 0, 0.1, "deg/s"), S16("HipRate", 16, 0.1, "deg/s"),
    S16("KneeRate", 32, 0.1, "deg/s"), S16("AnkleRate", 48, 0.1, "deg/s"),
};
static const rig_signal rig_cmd[] = { U8("Command", 0), U8("Argument", 8) };
#define OUT_FLAGS                                                                                   \
    BIT("ModelRunning", 56), BIT("Overflow", 57), BIT("InputMissing", 58), BIT("ForecastValid", 59), \
        BIT("Risk", 60)
static const rig_signal pred_grf[] = {
    S16("PredFz", 0, 0.5, "N"), S16("PredFy", 16, 0.5, "N"), S16("ResidualFz", 32, 0.5, "N"),
    U8("Seq", 48), OUT_FLAGS,
};
static const rig_signal pred_forecast[] = {
    S16("PeakFz", 0, 0.5, "N"), U16("PeakTime", 16, 0.1, "ms"), S16("PeakShankTorque", 32, 0.1, "N.m"),
    U8("Seq", 48), OUT_FLAGS,
};
static const rig_signal pred_internal[] = {
    S16("AnkleReaction", 0, 1.0, "N"), S16("KneeReaction", 16, 1.0, "N"), S16("ShankTorque", 32, 0.1, "N.m"),
    U8("Seq", 48), OUT_FLAGS,
};
static const rig_signal rig_status[] = {
    U8("State", 0), U8("ErrorBits", 8), U16("FramesDropped", 16, 1.0, ""), U16("SampleGaps", 32, 1.0, ""),
    U8("ArithOverflows", 48), U8("Sequence", 56),
};

const rig_message rig_messages[] = {
    { RIG_ID_FP_FORCE, "FP_FORCE", 8, "RIG_DAQ", fp_force, N_OF(fp_force) },
    { RIG_ID_FP_MOMENT, "FP_MOMENT", 8, "RIG_DAQ", fp_moment, N_OF(fp_moment) },
    { RIG_ID_EMG_A, "EMG_A", 8, "RIG_DAQ", emg_a, N_OF(emg_a) },
    { RIG_ID_EMG_B, "EMG_B", 8, "RIG_DAQ", emg_b, N_OF(emg_b) },
    { RIG_ID_TD_BODY, "TD_BODY", 8, "KINEMATICS", td_body, N_OF(td_body) },
    { RIG_ID_TD_ANGLES, "TD_ANGLES", 8, "KINEMATICS", td_angles, N_OF(td_angles) },
    { RIG_ID_TD_RATES, "TD_RATES", 8, "KINEMATICS", td_rates, N_OF(td_rates) },
    { RIG_ID_PRED_GRF, "PRED_GRF", 8, "CONTROLLER", pred_grf, N_OF(pred_grf) },
    { RIG_ID_PRED_FORECAST, "PRED_FORECAST", 8, "CONTROLLER", pred_forecast, N_OF(pred_forecast) },
    { RIG_ID_PRED_INTERNAL, "PRED_INTERNAL", 8, "CONTROLLER", pred_internal, N_OF(pred_internal) },
    { RIG_ID_RIG_STATUS, "RIG_STATUS", 8, "CONTROLLER", rig_status, N_OF(rig_status) },
    { RIG_ID_RIG_CMD, "RIG_CMD", 2, "OPERATOR", rig_cmd, N_OF(rig_cmd) },
};
const int rig_n_messages = N_OF(rig_messages);

const rig_message *rig_message_by_id(uint32_t id)
{
    int i;
    for (i = 0; i < rig_n_messages; ++i) {
        if (rig_messages[i].id == id) {
            return &rig_messages[i];
        }
    }
    return NULL;
}

const char *rig_decode_result_name(rig_decode_result r)
{
    switch (r) {
    case RIG_OK: return "ok";
    case RIG_UNKNOWN_ID: return "unknown id";
    case RIG_WRONG_DLC: return "wrong DLC";
    case RIG_RTR: return "remote request (RTR)";
    case RIG_ERROR_FRAME: return "error frame";
    case RIG_FD_FRAME: return "CAN FD frame";
    case RIG_EXTENDED_ID: return "29-bit id";
    }
    return "?";
}

uint64_t rig_bits_get(const uint8_t *data, unsigned start_bit, unsigned length)
{
    uint64_t v = 0;
    unsigned i;
    for (i = 0; i < length && start_bit + i < 64u; ++i) {
        unsigned b = start_bit + i;
        v |= (uint64_t)((data[b / 8u] >> (b % 8u)) & 1u) << i;
    }
    return v;
}

void rig_bits_set(uint8_t *data, unsigned start_bit, unsigned length, uint64_t value)
{
    unsigned i;
    for (i = 0; i < length && start_bit + i < 64u; ++i) {
        unsigned b = start_bit + i;
        uint8_t mask = (uint8_t)(1u << (b % 8u));
        if ((value >> i) & 1u) {
            data[b / 8u] |= mask;
        } else {
            data[b / 8u] &= (uint8_t)~mask;
        }
    }
}

rig_decode_result rig_decode(const hal_can_frame *f, rig_msg *out)
{
    int i;
    memset(out, 0, sizeof *out);
    if (f->flags & HAL_CAN_FLAG_ERR) {
        return RIG_ERROR_FRAME;
    }
    if (f->flags & HAL_CAN_FLAG_EFF) {
        return RIG_EXTENDED_ID;
    }
    out->msg = rig_message_by_id(f->id);
    if (f->flags & HAL_CAN_FLAG_FD) {
        return RIG_FD_FRAME;
    }
    if (f->flags & HAL_CAN_FLAG_RTR) {
        return RIG_RTR;
    }
    if (out->msg == NULL) {
        return RIG_UNKNOWN_ID;
    }
    if (f->len != out->msg->dlc) {
        return RIG_WRONG_DLC;
    }
    for (i = 0; i < out->msg->n_signals; ++i) {
        const rig_signal *s = &out->msg->signals[i];
        uint64_t u = rig_bits_get(f->data, s->start_bit, s->length);
        if (s->is_signed && s->length < 64u && (u >> (s->length - 1u)) & 1u) {
            /* sign-extend by arithmetic on unsigned values: no implementation-defined shifts */
            out->raw[i] = -(int64_t)((~u & ((1ull << s->length) - 1u)) + 1u);
        } else {
            out->raw[i] = (int64_t)u;
        }
    }
    return RIG_OK;
}

double rig_phys(const rig_msg *m, int i)
{
    const rig_signal *s = &m->msg->signals[i];
    return (double)m->raw[i] * s->scale + s->offset;
}

int rig_encode(const rig_message *msg, const double *phys, hal_can_frame *f)
{
    int i;
    int clamped = 0;
    memset(f, 0, sizeof *f);
    f->id = msg->id;
    f->len = msg->dlc;
    for (i = 0; i < msg->n_signals; ++i) {
        const rig_signal *s = &msg->signals[i];
        double lo = s->is_signed ? -(double)(1ull << (s->length - 1u)) : 0.0;
        double hi = s->is_signed ? (double)((1ull << (s->length - 1u)) - 1u) : (double)((1ull << s->length) - 1u);
        double r = (phys[i] - s->offset) / s->scale;
        int64_t raw;
        if (r != r) { /* NaN */
            r = 0.0;
            clamped++;
        } else {
            r = floor(r + 0.5);
            if (r < lo) {
                r = lo;
                clamped++;
            } else if (r > hi) {
                r = hi;
                clamped++;
            }
        }
        raw = (int64_t)r;
        rig_bits_set(f->data, s->start_bit, s->length, (uint64_t)raw & ((1ull << s->length) - 1u));
    }
    return clamped;
}
