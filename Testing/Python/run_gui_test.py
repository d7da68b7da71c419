"""Runs a recorded GUI session (ParaView's XML event playback) in the real paraview client and
counts its user actions.

    python3 run_gui_test.py <paraview> <events.xml> [--max-actions N] [--expect MARKER]

A user action is one event a user makes: a click on a button, menu entry or list item, a value
typed, or one mouse drag in a view (press, moves and release together). Events on the Python
shell's console, the "Lock View Size" menu entry and waits for the application (process_events,
pause) are the test harness, not actions. With
--max-actions the test fails when the session takes more. The client runs with --dr (no saved
settings, no welcome dialog) and must print every MARKER (by default the one the harness's
checks print when they pass). A client that hangs is killed and the session played once more."""

import argparse
import os
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET

HARNESS_OBJECTS = ("pythonShellDock/pythonShell/consoleWidget",)
HARNESS_ARGUMENTS = ("actionTesting_Window_Size", "Python Shell")
FOLLOW_UPS = ("mouseMove", "mouseRelease", "mouseWheel", "keyEvent")
HARNESS_COMMANDS = ("process_events", "pause")


def count_actions(path):
    actions = []
    for event in ET.parse(path).getroot().iter("pqevent"):
        obj, command, arguments = event.get("object", ""), event.get("command", ""), event.get("arguments", "")
        if obj.endswith(HARNESS_OBJECTS) or arguments in HARNESS_ARGUMENTS or command in FOLLOW_UPS + HARNESS_COMMANDS:
            continue
        actions.append("%s %s %s" % (obj.rsplit("/", 1)[-1], command, arguments))
    return actions


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("paraview")
    parser.add_argument("events")
    parser.add_argument("--max-actions", type=int, default=0)
    parser.add_argument("--expect", action="append", default=[],
                        help="text the client must print (repeatable; default SPARSEVR-GUI-CHECKS-PASSED)")
    parser.add_argument("--timeout", type=float, default=600,
                        help="seconds for the whole test: two attempts of 0.4 of it each at most")
    args = parser.parse_args()

    actions = count_actions(args.events)
    print("%d GUI actions from the opened volume:" % len(actions))
    for i, a in enumerate(actions, 1):
        print("  %2d. %s" % (i, a))
    sys.stdout.flush()
    # Each session takes 10-30 s. Once, on a loaded machine, the client stopped at the first event
    # with the View menu open and never reached the Python shell (QtTesting's menu playback);
    # a client that does not exit within 0.4 of the timeout is killed, its output printed, and
    # the session played once more. A session that hangs twice fails.
    attempt_timeout = 0.4 * args.timeout
    for attempt in (1, 2):
        client = subprocess.Popen([args.paraview, "--dr", "--test-script=%s" % args.events, "--exit"],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            output, _ = client.communicate(timeout=attempt_timeout)
            hung = False
        except subprocess.TimeoutExpired:
            os.killpg(client.pid, signal.SIGKILL)  # the client and anything it started
            output, _ = client.communicate()
            hung = True
        output = output.decode("utf-8", "replace")
        print(output)
        if not hung:
            break
        print("GUI session attempt %d did not finish within %.0f s (its output is above)%s"
              % (attempt, attempt_timeout, "; playing it once more" if attempt == 1 else ""))
        sys.stdout.flush()
    failures = []
    if hung:
        failures.append("paraview did not finish the session within %.0f s, twice" % attempt_timeout)
    if args.max_actions and len(actions) > args.max_actions:
        failures.append("the session takes %d actions, more than %d" % (len(actions), args.max_actions))
    if not hung and client.returncode != 0:
        failures.append("paraview exited with status %d" % client.returncode)
    for marker in args.expect or ["SPARSEVR-GUI-CHECKS-PASSED"]:
        if marker not in output:
            failures.append("paraview did not print %r" % marker)
    for f in failures:
        print("GUI TEST FAILED: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
