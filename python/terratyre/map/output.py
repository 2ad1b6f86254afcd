"""The map tool's files, written as the command line writes its own
(src/cli/output_file.c): every output checked before any work, each
written to an unpredictable temporary created exclusively beside it (never
through a planted link), renamed into place only when complete, and the
temporaries removed on an error, Ctrl-C, SIGTERM or SIGHUP."""
import os
import signal
import stat
import tempfile


class OutputError(ValueError):
    """An output that cannot be written as asked: the message names it."""


def check_outputs(outputs, inputs):
    """Refuses, before any work, an output that is not a new or regular file
    (renaming onto a device or a FIFO would replace it, and opening a FIFO
    would block), whose folder is missing, or that is one of the inputs."""
    for path in outputs:
        if os.path.lexists(path):
            mode = os.lstat(path).st_mode
            if stat.S_ISLNK(mode) and not os.path.exists(path):
                raise OutputError(f"{path} is a symbolic link to nothing: remove it or give another name")
            if not stat.S_ISREG(os.stat(path).st_mode):
                raise OutputError(f"{path} exists and is not a regular file (a device, a folder, a pipe?): "
                                  f"give a new file or a regular one to replace")
            for name, source in inputs.items():
                if source and os.path.exists(source) and os.path.samefile(path, source):
                    raise OutputError(f"{path} is the {name} this map reads: give the output another name")
        folder = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(folder):
            raise OutputError(f"{path}: the folder {folder} does not exist")


class Writer:
    """Temporaries beside their targets, renamed into place by commit() and
    removed by close() if still there.  A context manager: SIGTERM and
    SIGHUP raise SystemExit inside it, so the cleanup runs."""

    def __init__(self):
        self._temporaries = {}
        self._handlers = {}

    def temporary(self, path):
        """A new empty file beside path (O_EXCL, a random name) to write into."""
        folder, base = os.path.split(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(prefix=f".{base}.partial-", dir=folder)
        os.close(fd)
        self._temporaries[tmp] = path
        return tmp

    def commit(self, tmp):
        """The temporary, complete, replaces its target (a link is written
        through: the file it names is replaced, the link kept)."""
        path = self._temporaries.pop(tmp)
        target = os.path.realpath(path) if os.path.islink(path) else path
        if os.path.exists(target):
            os.chmod(tmp, stat.S_IMODE(os.stat(target).st_mode))
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, target)

    def close(self):
        for tmp in list(self._temporaries):
            try:
                os.remove(tmp)
            except FileNotFoundError:
                pass
        self._temporaries.clear()

    def __enter__(self):
        for sig in (signal.SIGTERM, signal.SIGHUP):
            try:
                self._handlers[sig] = signal.signal(sig, _exit_on)
            except ValueError:  # not the main thread: the caller's signals stay its own
                pass
        return self

    def __exit__(self, *exc):
        self.close()
        for sig, handler in self._handlers.items():
            signal.signal(sig, handler)
        self._handlers.clear()
        return False


def _exit_on(signum, frame):
    raise SystemExit(128 + signum)
