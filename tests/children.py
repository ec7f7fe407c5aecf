"""Starting tidyplan as a child process that Ctrl-C reaches, wherever the suite itself runs."""

import signal


def sigint_as_in_a_terminal() -> None:
    """A Popen `preexec_fn`: SIGINT back to its default in the child. A shell starts its background jobs
    (nohup, `&` in a script, some CI runners) with SIGINT ignored, an ignored signal stays ignored across
    exec, and Python then installs no KeyboardInterrupt handler: a test sending SIGINT would wait in vain."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
