"""The ``autocop`` command's entry point (the console script and ``python -m autocop_cli``).

A Ctrl-C pressed while the command starts (importing typer, click and autocop's CLI, about a
tenth of a second) would be a ``KeyboardInterrupt`` traceback, or be lost inside an import:
SIGINT is held back until ``cli.main``'s handler is in place, and arrives there. Once the command
is done, it is held back again: pressed while Python shuts down (after the command wrote its
files and said so), it would kill the process with SIGINT, whose status (130) says interrupted,
or be dropped, by chance; held, the process ends with the status of what the command did.
Not while a thread that Python waits for at exit runs: Ctrl-C must still end that wait, and
does, with status 130 (even after a Ctrl-C that ended the command, which ignores a second one).
"""

from autocop_cli import interrupts


def main() -> None:
    held = interrupts.hold()
    from autocop_cli import cli

    try:
        cli.main(held_interrupts=held)
    finally:
        if _threads_to_wait_for():  # Ctrl-C must still end Python's wait for them
            interrupts.end_at_interrupt()
        else:
            interrupts.hold()


def _threads_to_wait_for() -> bool:
    """Whether a thread Python waits for at exit is running (a user's simulator may leave one)."""
    import threading

    return any(thread.is_alive() and not thread.daemon for thread in threading.enumerate()
               if thread is not threading.main_thread())


if __name__ == "__main__":
    main()
