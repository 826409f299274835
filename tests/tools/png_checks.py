"""Checks shared by the tests of the figure tools."""

import os

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_ok(test, path, max_bytes):
    """path is a PNG file of a plausible size: more than 2 kB (something was drawn), at most
    max_bytes (small figures)."""
    test.assertTrue(os.path.isfile(path), path)
    with open(path, "rb") as f:
        test.assertEqual(f.read(8), PNG_SIGNATURE, path)
    size = os.path.getsize(path)
    test.assertGreater(size, 2000, f"{path}: suspiciously small")
    test.assertLess(size, max_bytes, f"{path}: {size} bytes")
