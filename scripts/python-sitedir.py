"""python-sitedir.py PREFIX - the directory under PREFIX where this Python
looks for modules (make install's default PYTHONDIR).

The first entry of sys.path under PREFIX that is a site-packages or
dist-packages directory (Debian: /usr/local/lib/python3.X/dist-packages for
/usr/local, /usr/lib/python3/dist-packages for /usr); otherwise the
posix_prefix scheme's purelib with PREFIX as its base
(PREFIX/lib/python3.X/site-packages), which is then not on sys.path and
needs PYTHONPATH."""
import os
import sys
import sysconfig

prefix = os.path.normpath(sys.argv[1])
for p in sys.path:
    rel = os.path.relpath(os.path.normpath(p), prefix).split(os.sep)
    if rel[0] in ('lib', 'lib64') and len(rel) in (3, 4) \
            and rel[-1] in ('site-packages', 'dist-packages'):
        print(os.path.normpath(p))
        break
else:
    print(sysconfig.get_path('purelib', 'posix_prefix', vars={'base': prefix, 'platbase': prefix}))
