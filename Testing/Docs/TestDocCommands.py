# SPDX-License-Identifier: BSD-3-Clause
"""The documentation runner's own test: it passes a page whose commands do what it says, and
fails one whose example is broken, whose output differs, that uses a placeholder, or that says
nothing of what its commands print. Arguments: BUILD SOURCE DATA SCRATCH."""

import io
import os
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_commands  # noqa: E402

BUILD, SOURCE, DATA, SCRATCH = (os.path.abspath(path) for path in sys.argv[1:5])
os.makedirs(SCRATCH, exist_ok=True)
FENCE = "```"


def page(text):
    """A page written to a temporary file, its ``` fences written as '~~~' here."""
    handle, path = tempfile.mkstemp(suffix=".md", dir=SCRATCH)
    with os.fdopen(handle, "w") as stream:
        stream.write(textwrap.dedent(text).replace("~~~", FENCE))
    return path


class DocCommandsTest(unittest.TestCase):
    def run_page(self, text):
        report = io.StringIO()
        failed = doc_commands.run_pages([(page(text), "page.md")], os.path.join(SCRATCH, "run"),
                                        BUILD, SOURCE, DATA, out=report)
        return failed, report.getvalue()

    def test_commands_that_do_what_the_page_says_pass(self):
        failed, report = self.run_page("""
            ~~~
            mocap info ../shared/data/cmu-bvh/07/07_01.bvh
            mocap export ../shared/data/cmu-bvh/07/07_01.bvh --frames 0 -o first.csv
            ~~~

            <!-- expect
            1 stdout "317 at 120.00 Hz"
            2 file first.csv "07_01.bvh,0,"
            2 stderr "wrote first.csv: 38 rows"
            -->
            """)
        self.assertEqual(failed, 0, report)
        self.assertIn("ok   page.md:3: mocap info", report)

    def test_a_broken_example_fails(self):
        # The recording does not exist: the command exits 1 and the page test fails with it.
        failed, report = self.run_page("""
            ~~~
            mocap info ../shared/data/cmu-bvh/07/07_99.bvh
            ~~~

            <!-- expect
            1 stdout "at 120.00 Hz"
            -->
            """)
        self.assertEqual(failed, 1, report)
        self.assertIn("FAIL page.md:3: mocap info ../shared/data/cmu-bvh/07/07_99.bvh", report)
        self.assertIn("expected exit status 0, found 1", report)
        self.assertIn("07_99.bvh: expected a motion file or folder", report)

    def test_output_that_differs_from_the_page_fails(self):
        failed, report = self.run_page("""
            ~~~
            mocap info ../shared/data/cmu-bvh/07/07_01.bvh
            ~~~

            <!-- expect
            1 stdout "318 at 120.00 Hz"
            -->
            """)
        self.assertEqual(failed, 1, report)
        self.assertIn("expected stdout to contain '318 at 120.00 Hz', found it without", report)

    def test_a_file_not_written_or_without_its_text_fails(self):
        failed, report = self.run_page("""
            ~~~
            mocap export ../shared/data/cmu-bvh/07/07_01.bvh --frames 0 > first.csv
            ~~~

            <!-- expect
            1 file second.csv
            1 file first.csv "07_01.bvh,1,"
            -->
            """)
        self.assertEqual(failed, 1, report)
        self.assertIn("expected it to write second.csv, found no such file", report)
        self.assertIn("expected first.csv to contain '07_01.bvh,1,'", report)

    def test_placeholders_are_refused(self):
        failed, report = self.run_page("""
            ~~~
            mocap info FILE
            mocap query DB.mocapidx --example walk.bvh:START-END --top K
            mocap info <recording>
            mocap info a.bvh b.bvh ...
            ~~~

            <!-- expect
            1 stdout "frames"
            2 stdout "frames"
            3 stdout "frames"
            4 stdout "frames"
            -->
            """)
        self.assertEqual(failed, 4, report)
        for name in ("FILE", "DB.mocapidx, walk.bvh:START-END", "<recording>", "..."):
            self.assertIn("found placeholders " + name, report)

    def test_a_block_without_checks_of_its_output_fails(self):
        for checks, message in (("", "expected '<!-- expect' after the command block"),
                                ("<!-- expect\n1 exit 0\n-->", "found only its exit status"),
                                ("<!-- expect\n2 stdout \"x\"\n-->", "expected a command number from 1 to 1")):
            failed, report = self.run_page("~~~\nmocap --version\n~~~\n\n" + checks + "\n")
            self.assertEqual(failed, 1, report)
            self.assertIn(message, report)

    def test_continuations_multiline_quotes_assignments_and_skips(self):
        commands = doc_commands.read_page(page("""
            Output is not run:

            ~~~text
            mocap nothing
            ~~~

            ~~~
            K=../shared/data/hdm05/kickLFront1Reps
            mocap info $K/HDM_bd_kickLFront1Reps_001_120.amc \\
              --json
            python3 -c '
            print("two lines")'
            bash .ci/bootstrap run
            ~~~

            <!-- expect
            1 stdout "\\"frames\\": 129"
            2 stdout "two lines\\n"
            3 skip "builds the tree"
            -->
            """))
        self.assertEqual([c.text for c in commands],
                         ["mocap info $K/HDM_bd_kickLFront1Reps_001_120.amc --json",
                          "python3 -c '\nprint(\"two lines\")'", "bash .ci/bootstrap run"])
        self.assertEqual(commands[0].prefix, "K=../shared/data/hdm05/kickLFront1Reps; ")
        self.assertEqual(commands[0].checks, [("stdout", '"frames": 129')])
        self.assertEqual(commands[1].checks, [("stdout", "two lines\n")])
        self.assertEqual(commands[2].checks, [("skip", "builds the tree")])

    def test_the_project_pages_have_commands_and_checks(self):
        pages = ["README.md", "Documentation/UserGuide.md"] + sorted(
            "Documentation/Commands/" + name
            for name in os.listdir(os.path.join(SOURCE, "Documentation", "Commands")))
        for name in pages:
            commands = doc_commands.read_page(os.path.join(SOURCE, name), name)
            self.assertTrue(commands, name)
            for command in commands:
                self.assertFalse(doc_commands.placeholders(command), f"{name}:{command.line}")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
