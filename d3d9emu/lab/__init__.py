"""Lab tools (explain, report, stability, bench, gallery, goldens), apart from what a program needs at run
time. They reach a device only through ``device.emu``."""
