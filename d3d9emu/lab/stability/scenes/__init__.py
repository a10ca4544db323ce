"""The catalogue's scenes by topic: each ``draw(device, x)`` sets up a device and draws with the stiff
input ``x``, through the device's D3D9 methods only (so a ScriptDevice writes the same draw as a script);
beside them the checks of what D3D9 defines for the image."""
