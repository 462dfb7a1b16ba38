// The malformed fixtures of tests/data (bad_*.fap) with the line and the words the error must
// name; shared by the reader test and the `sfae info` test so both hold the same cases.
#pragma once

#include <array>

struct BadFapCase
{
  const char* file;
  int line; ///< 0 = the error is about the whole file
  const char* expected;
};

inline constexpr std::array<BadFapCase, 32> kBadFapCases = {{
    {"bad_empty.fap", 0, "empty file: expected a header line '<version> <name> <fps> <nframes>'"},
    {"bad_comments_only.fap", 3, "no header: expected a header line"},
    {"bad_header_missing_fields.fap", 1,
     "header has 3 field(s), expected '<version> <name> <fps> <nframes>'"},
    {"bad_header_is_mask.fap", 1, "found a mask line where the header was expected"},
    {"bad_version.fap", 1,
     "expected a version number (2.0 or 2.1) as the header's first field, "
     "found 'v2.1'"},
    {"bad_fps_text.fap", 1, "expected the frame rate (a finite number > 0)"},
    {"bad_fps_zero.fap", 1,
     "frame rate (a finite number > 0) as the header's next-to-last field, "
     "found '0'"},
    {"bad_fps_negative.fap", 1, "found '-25'"},
    {"bad_fps_nan.fap", 1,
     "frame rate (a finite number > 0) as the header's next-to-last field, "
     "found 'nan'"},
    {"bad_nframes_text.fap", 1,
     "expected the frame count (an integer >= 0) as the header's last "
     "field, found 'ten'"},
    {"bad_nframes_negative.fap", 1, "expected the frame count (an integer >= 0)"},
    {"bad_nframes_overflow.fap", 1, "frame count '99999999999999999999999' is too large"},
    {"bad_mask_67_flags.fap", 2, "mask line has 67 flag(s), expected 68 flags"},
    {"bad_mask_70_flags.fap", 2, "mask line has 70 flag(s), expected 68 flags"},
    {"bad_mask_flag_2.fap", 2, "mask flag 2 (FAP 2) is '2', expected 0 or 1"},
    {"bad_values_too_few.fap", 3,
     "value line has 2 value(s) after the frame number, the mask on line 2 asks for 3"},
    {"bad_values_too_many.fap", 3,
     "value line has 6 value(s) after the frame number, the mask on line 2 asks for 5 (FAP 1 "
     "takes 4"},
    {"bad_missing_value_line.fap", 3, "this looks like a mask line: is a value line missing?"},
    {"bad_frame_backwards.fap", 7, "frame number 3 goes backwards (previous frame is 5)"},
    {"bad_frame_repeated.fap", 5, "frame number 4 repeats the previous frame's number"},
    {"bad_frame_negative.fap", 3,
     "expected a frame number (an integer 0..2147483647) at the start "
     "of the value line, found '-1'"},
    {"bad_value_nan.fap", 5, "FAP 3 (open_jaw): expected a finite number, found 'nan'"},
    {"bad_value_inf.fap", 3, "FAP 48 (head_pitch): expected a finite number, found '-inf'"},
    {"bad_value_overflow.fap", 3, "FAP 3 (open_jaw): value '1e400' is out of range"},
    {"bad_value_huge.fap", 3, "FAP 3 (open_jaw): value '1e12' is out of range"},
    {"bad_value_text.fap", 3, "FAP 3 (open_jaw): expected a number, found '12a'"},
    {"bad_value_hex.fap", 3, "FAP 3 (open_jaw): expected a number, found '0x1A'"},
    {"bad_cut_after_mask.fap", 4,
     "mask line without its value line: the file ends in the middle "
     "of a frame"},
    {"bad_binary.fap", 1, "binary data (byte '\\x00') where text was expected"},
    {"bad_viseme_range.fap", 3, "FAP 1 viseme_select1: expected an integer 0..14, found '15'"},
    {"bad_expression_noninteger.fap", 3,
     "FAP 2 expression_intensity1: expected an integer 0..63, found '12.5'"},
    {"bad_greta_select_range.fap", 3,
     "FAP 2 expression_select1: expected an integer 0..6, found '7'"},
}};
