"""What the client/server tests share (run by pvpython; this folder is on their sys.path)."""


def listening(port):
    """Whether a socket listens on `port` (from /proc/net/tcp and tcp6)."""
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = open(name).read().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            cols = line.split()
            if int(cols[1].split(":")[1], 16) == port and cols[3] == "0A":
                return True
    return False
