#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Comments say why, not how fast (CONTRIBUTING.md, "Style"): no comment in src/, include/ or
# python/ quotes a timing, and none points into bench/README.md or bench/HISTORY.md by a
# section title; the figures live in bench/ (a comment says "measured in bench/" at most).
# Reads the C++ comments (`//`, `///`) and Python's (`#`); consecutive comment lines are read
# as one text, so that a figure or a title split over two lines is still found.
#
# A timing is a duration (a number and ms, µs, us, ns or s) that reads as measured: two of
# them around an arrow ("110 -> 80 ms"), one after a word of measurement (took, costs,
# about, ...) or before one (faster, less, ...), one a rate ("14 µs a page"), one "of"
# another ("40 ms of its 0.45 s"), or one on a machine ("6 s on 2 cores"). A parameter is no
# timing: "waits 1.5 s", "a sleep from 50 µs to 1 ms", "the light at 0.75 s". The rules are
# tried on examples of both first.
#   tests/comment_figures.sh SOURCE_DIR
set -euo pipefail
src=${1:?usage: comment_figures.sh SOURCE_DIR}
cd "$src"

# Prints FILE:LINE: what it found, for each comment text (LINE: the text's first line), and
# exits 1 if it found any.
# shellcheck disable=SC2016  # Perl's, not the shell's
prog='
use strict;
use warnings;
my $num = qr/\d+(?:[.,]\d+)?/;
my $unit = qr/(?:ms|µs|us|ns|s)(?![\w²³])/;
my $dur = qr/$num(?:[- ]?(?:ms|µs|us|ns)|\ s)(?![\w²³])/;
my $measure = qr/\b(?:took|takes?|taking|cost(?:s|ing)?|spen[dt]s?|spending|needs?|needed|
    saved?|saves|saving|gain(?:s|ed)?|lost|about|around|roughly|nearly|almost|median|
    measured|against|versus|vs)\b/x;
my @rules = (
    [qr/$num(?:\s?$unit)?\s?(?:->|→)\s?$dur/, "a timing before and after"],
    [qr/$dur\s?(?:->|→)\s?$num/, "a timing before and after"],
    [qr/$measure(?:\W+\w+){0,3}?\W+$dur/, "a measured timing"],
    [qr/$dur\s(?:faster|slower|less|more|longer|shorter|saved)\b/, "a measured timing"],
    [qr/$num[- ]?(?:ms|µs|us|ns)\s(?:a|an|per|each)\s\w/, "a timing per unit of work"],
    [qr/$dur\sof\s(?:its|the|a|an)\s(?:$num|\w+\s$num)/, "a timing as a part of another"],
    [qr/$dur\s(?:on|with)\s(?:a|an|the|this|that|one|two|\d+)[- ](?:\S+\s){0,2}?
        (?:machines?|cores?|CPUs?|threads?|VMs?|hosts?)\b/x, "a timing on a machine"],
    [qr/bench\/(?:README|HISTORY)(?:\.md)?\W{0,3}["“]/, "a section title of bench/"],
);
my $bad = 0;
for my $file (@ARGV) {
    open(my $in, "<", $file) or die "$file: $!\n";
    my $python = $file =~ /\.py$/;
    my ($text, $first) = ("", 0);
    my $check = sub {
        return if $text eq "";
        for my $rule (@rules) {
            my ($re, $what) = @$rule;
            while ($text =~ /$re/g) {
                print "$file:$first: $what in a comment: \"$&\"\n";
                $bad = 1;
            }
        }
        $text = "";
    };
    while (my $line = <$in>) {
        chomp $line;
        # The comment of this line: after // (not in a URL nor a string) or, in Python, #.
        my $comment;
        if ($python) {
            $comment = $1 if $line =~ /(?:^|\s)#\s?(.*)$/;
        } else {
            $comment = $1 if $line =~ m{(?<![:"\x27\\])//+<?\s?(.*)$};
        }
        my $alone = defined $comment && ($python ? $line =~ /^\s*#/ : $line =~ m{^\s*//});
        if ($alone && $text ne "") {
            $text .= " " . $comment;
            next;
        }
        $check->();
        next unless defined $comment;
        ($text, $first) = ($comment, $.);
        $check->() unless $alone;  # a comment after code is a text of its own
    }
    $check->();
    close $in;
}
exit $bad;
'
scan() { perl -CSD -Mutf8 -e "$prog" "$@"; }

# The rules on examples: each of the 9 texts of timings.* found, nothing in parameters.cpp.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/timings.cpp" <<'TEXT'
// Its build 110 -> 80 ms in a fresh process.
int a;
// S2's triangles took one thread 5 ms while the other waited.
int b;
// The first write costs 14 µs a page here.
int c;
// The encoder used to run alone (S2: 40 ms of its
// 0.45 s with the other core idle).
int d;
int e;  // about 30 ms in CI
// The frames take about 6 s on 2 cores.
int f;
// (bench/README.md, "S2: the whole process").
int g;
// Measured (bench/HISTORY.md,
// "Huge pages, machine by machine").
TEXT
printf 'x = 1  # 16 samples: 4 took under 50 ms.\n' >"$work/timings.py"
cat >"$work/parameters.cpp" <<'TEXT'
// A sleep backing off from 50 µs to 1 ms, so that waking to poll takes no time from the
// rendering; WebP's timestamps are whole milliseconds: some would be 0 ms.
// The signal waits 1.5 s; each frame held 1/12 s; the light at 0.75 s; 5 s at 2 fps; after
// 5 s and 1 s a MiB of the file; segment s from vertex 2s to 2s + 1; measured in bench/.
const char* kUrl = "http://127.0.0.1:8080/";  // the viewer's page
TEXT
texts=$(scan "$work/timings.cpp" "$work/timings.py" | cut -d: -f1,2 | sort -u | wc -l || true)
if [ "$texts" -ne 9 ]; then
    echo "comment_figures: the rules found $texts of the 9 timings in their examples:" >&2
    scan "$work/timings.cpp" "$work/timings.py" >&2 || true
    exit 1
fi
if ! scan "$work/parameters.cpp" >&2; then
    echo "comment_figures: the rules took the parameters above for timings" >&2
    exit 1
fi

mapfile -t files < <( (git ls-files -- src include python 2>/dev/null ||
    find src include python -type f) | grep -E '\.(h|hpp|cpp|cc|py)$' | sort)
[ ${#files[@]} -gt 0 ] || { echo "comment_figures: no sources under $src" >&2; exit 1; }
if ! scan "${files[@]}"; then
    echo "comment_figures: say why in the comment, and put the figures in bench/README.md" \
        "(the latest) or bench/HISTORY.md (the experiment); \"measured in bench/\" at most."
    exit 1
fi
