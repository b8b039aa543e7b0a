# freecadcmd entry of cad/freecad/export (arguments in the environment).
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cadolp_export
cadolp_export.headless()
