/*
 * candump_log.h — the `candump -l` log format of can-utils, read and written.
 *
 *     (1700000000.000000) can0 100#0A00F4FF64000701
 *
 * One frame a line: "(seconds.microseconds) interface frame". The frame is
 * can-utils' compact ASCII form (lib.c parse_canframe/snprintf_canframe):
 *     123#DEADBEEF        classic, 3 hex digits = 11-bit id, 0..8 data bytes
 *     12345678#00         8 hex digits = 29-bit id (or an error frame when
 *                         bit 0x20000000, CAN_ERR_FLAG, is set)
 *     123#R  123#R4       remote request, optional DLC digit
 *     123##1AABB          CAN FD: "##", one flags nibble, 0..64 data bytes
 * Data bytes may be separated by '.'. The fraction may have 9 digits
 * (nanoseconds), as canplayer accepts. A trailing " R" / " T" (candump -x:
 * received / transmitted) is accepted; the recorder writes " T" for frames
 * this program sent.
 *
 * Non-frame lines (canplayer skips every line not starting with '('):
 *     DROPCOUNT: dropped 3 CAN frames on 'can0' socket (total drops 7)
 *                         — written by candump -d when the kernel dropped
 *                           frames (SO_RXQ_OVFL); read back as a drop event
 *     RECORDER-OVERFLOW: lost 5 CAN frames (total 5)
 *                         — written by this project's recorder when its
 *                           queue was full; read back as a loss event
 * Blank lines are skipped. Anything else is a malformed line, reported with
 * its line number by the reader.
 *
 * Parsers take explicit lengths (a line may hold NUL bytes) and never read
 * past them.
 */
#ifndef HAL_CANDUMP_LOG_H
#define HAL_CANDUMP_LOG_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "can_frame.h"

#define CANDUMP_IFNAME_MAX 16   /* IFNAMSIZ: 15 characters and the NUL */
#define CANDUMP_LINE_MAX 256    /* longest valid line: FD 64 bytes with dots ~ 230 */

typedef enum candump_kind {
    CANDUMP_BLANK = 0,  /* empty or whitespace-only line */
    CANDUMP_FRAME,      /* a frame: entry.frame, entry.iface */
    CANDUMP_DROPCOUNT,  /* kernel drops noted by candump/recorder: entry.dropped, entry.drops_total */
    CANDUMP_OVERFLOW,   /* recorder queue overflow: entry.dropped, entry.drops_total */
    CANDUMP_BAD         /* malformed: entry.error says why */
} candump_kind;

typedef struct candump_entry {
    candump_kind kind;
    hal_can_frame frame;
    char iface[CANDUMP_IFNAME_MAX];
    uint32_t dropped;      /* frames lost since the previous note */
    uint32_t drops_total;  /* running total the note states */
    const char *error;     /* CANDUMP_BAD: static description */
} candump_entry;

/* Parse one line (without or with its trailing "\n" / "\r\n"); len bytes of
 * s are read, NUL bytes included. Fills *e and returns e->kind. */
candump_kind candump_parse_line(const char *s, size_t len, candump_entry *e);

/* Parse the compact frame text "ID#DATA" (len bytes). Returns 1 and fills
 * *f (t_us untouched), or 0 and sets *error. */
int candump_parse_frame(const char *s, size_t len, hal_can_frame *f, const char **error);

/* Format "ID#DATA" into buf. Returns the length written (excluding NUL), or
 * -1 if size is too small or the frame is invalid (bad length, id). */
int candump_format_frame(char *buf, size_t size, const hal_can_frame *f);

/* Format a whole log line with "\n": the frame's t_us, iface, the frame
 * and " T" if HAL_CAN_FLAG_TX is set. Returns the length or -1. */
int candump_format_line(char *buf, size_t size, const hal_can_frame *f, const char *iface);

/* The can-utils DROPCOUNT line (with "\n"), as candump -l -d writes it. */
int candump_format_dropcount(char *buf, size_t size, uint32_t dropped, uint32_t total, const char *iface);
/* The recorder's overflow line (with "\n"). */
int candump_format_overflow(char *buf, size_t size, uint32_t lost, uint32_t total);

/* A bounded line reader over a FILE: reports over-long lines and NUL bytes
 * as malformed (with the line number) instead of splitting or truncating
 * them silently. */
typedef struct candump_reader {
    FILE *fp;
    long line_no;           /* number of the line last returned */
    char buf[CANDUMP_LINE_MAX + 2];
} candump_reader;

void candump_reader_init(candump_reader *r, FILE *fp);
/* Read and parse the next line. Returns 1 with *e filled (any kind), 0 at
 * end of file, -1 on a read error (errno set). */
int candump_reader_next(candump_reader *r, candump_entry *e);

#endif
