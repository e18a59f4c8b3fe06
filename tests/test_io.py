"""Bounded reads and atomic writes (fuzzyslide._io), called directly.

The command-line view of the same rules (a FIFO or a device given to ``fuzzyslide show``, the
mode of a written file, SIGTERM during a write) is in tests/test_hostile.py; this module checks
the functions' own contract: what is refused and with which message, where a decoding error is
(against an independent count of lines, columns and bytes), and that a failed write leaves the
old file and no temporary file.
"""

from __future__ import annotations

import codecs
import os
import socket
import stat
import tempfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide._io import (
    MAX_DATA_FILE_BYTES,
    MAX_RULEBASE_BYTES,
    atomic_output,
    atomic_write_text,
    decode_utf8,
    nesting_line,
    read_input_bytes,
    read_input_text,
)
from fuzzyslide.errors import FileError, RuleBaseError

needs_posix = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes and devices are POSIX")


def _write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def _refusal(path: Path | str, **options: int) -> str:
    with pytest.raises(FileError) as info:
        read_input_bytes(path, **options)
    assert info.value.path == os.fspath(path)
    return info.value.message


def test_the_limits_are_the_documented_sizes() -> None:
    assert MAX_RULEBASE_BYTES == 64 * 2**20 and MAX_DATA_FILE_BYTES == 256 * 2**20


# ------------------------------------------------------------------------- what is read


def test_a_directory_is_refused_naming_it(tmp_path: Path) -> None:
    assert _refusal(tmp_path) == "expected a regular file, but found a directory"
    with pytest.raises(FileError, match="found a directory"):
        read_input_text(tmp_path)


@needs_posix
def test_a_fifo_is_refused_before_it_is_opened(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)  # no writer: an open for reading without the check would block
    assert _refusal(fifo) == "expected a regular file, but found a FIFO (named pipe)"


@needs_posix
def test_a_character_device_and_a_socket_are_refused() -> None:
    assert _refusal("/dev/null") == "expected a regular file, but found a character device"
    with tempfile.TemporaryDirectory() as folder:  # short: a socket path has ~100 bytes at most
        path = os.path.join(folder, "s")
        with socket.socket(socket.AF_UNIX) as server:
            server.bind(path)
            assert _refusal(path) == "expected a regular file, but found a socket"


def test_a_symlink_to_a_regular_file_is_read(tmp_path: Path) -> None:
    target = _write(tmp_path / "real.txt", b"content")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    assert read_input_bytes(link) == b"content"


def test_a_missing_file_is_an_os_error_not_a_file_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError) as info:
        read_input_bytes(tmp_path / "absent.toml")
    assert not isinstance(info.value, FileError)


@pytest.mark.parametrize("size", [0, 1, 4, 5])
def test_a_file_is_accepted_up_to_the_limit_and_refused_beyond(tmp_path: Path, size: int) -> None:
    path = _write(tmp_path / "data.csv", b"z" * size)
    if size <= 4:
        assert read_input_bytes(path, limit=4) == b"z" * size
    else:
        assert _refusal(path, limit=4) == f"expected at most 4 bytes, but the file has {size}"


def test_a_sparse_file_over_the_default_limit_is_refused_unread(tmp_path: Path) -> None:
    huge = tmp_path / "huge.toml"
    with huge.open("wb") as handle:
        handle.truncate(MAX_RULEBASE_BYTES + 1)
    assert _refusal(huge) == f"expected at most {MAX_RULEBASE_BYTES} bytes, but the file has {MAX_RULEBASE_BYTES + 1}"


@pytest.mark.skipif(not os.path.exists("/proc/self/status"), reason="needs Linux /proc")
def test_a_file_that_reports_no_size_but_has_more_is_still_bounded() -> None:
    # /proc files are regular with st_size 0: only the bounded read can see that they are larger.
    assert os.stat("/proc/self/status").st_size == 0
    assert _refusal("/proc/self/status", limit=10) == "expected at most 10 bytes, but the file has more"


# ------------------------------------------------------------------------- text


def test_a_leading_byte_order_mark_is_dropped_and_nothing_else(tmp_path: Path) -> None:
    marked = _write(tmp_path / "bom.toml", codecs.BOM_UTF8 + "a = 'é'\r\n".encode())
    assert read_input_text(marked) == "a = 'é'\r\n"  # line endings as they are
    inner = _write(tmp_path / "inner.toml", b"a" + codecs.BOM_UTF8)
    assert read_input_text(inner) == "a\ufeff"
    assert read_input_text(_write(tmp_path / "only.toml", codecs.BOM_UTF8)) == ""


def test_non_utf8_text_names_line_column_and_byte(tmp_path: Path) -> None:
    path = _write(tmp_path / "latin1.fis", codecs.BOM_UTF8 + "first\nnaïve\n".encode("latin-1"))
    with pytest.raises(RuleBaseError) as info:
        read_input_text(path)
    error = info.value
    assert isinstance(error, ValueError) and error.path == str(path)
    assert error.problems == [
        (
            "line 2, column 3 (byte 11)",
            "not UTF-8 text: byte 0xef cannot be decoded (invalid continuation byte); save the file as UTF-8",
        )
    ]


def test_a_truncated_multibyte_character_is_shown_as_its_bytes() -> None:
    with pytest.raises(RuleBaseError) as info:
        decode_utf8("ok €".encode()[:-1], "cut.toml")
    where, what = info.value.problems[0]
    assert where == "line 1, column 4 (byte 3)"
    assert what.startswith("not UTF-8 text: bytes 0xe2 0x82 cannot be decoded (unexpected end of data)")


_TEXT = st.text(st.characters(exclude_categories=("Cs",)), max_size=40)


@given(before=_TEXT, after=_TEXT, bom=st.booleans())
def test_the_place_of_a_bad_byte_is_where_it_was_put(before: str, after: str, bom: bool) -> None:
    # 0xff never occurs in UTF-8, so the first undecodable byte is the one inserted.
    prefix = (codecs.BOM_UTF8 if bom else b"") + before.encode()
    data = prefix + b"\xff" + after.encode()
    with pytest.raises(RuleBaseError) as info:
        decode_utf8(data, "text")
    counted = before if bom else before.removeprefix("\ufeff")  # only a leading byte order mark is dropped
    last_line = counted.split("\n")[-1]
    expected = f"line {counted.count(chr(10)) + 1}, column {len(last_line) + 1} (byte {len(prefix)})"
    assert info.value.problems[0][0] == expected
    assert str(info.value).startswith(f"text: {expected}: not UTF-8 text: byte 0xff cannot be decoded")


@given(text=_TEXT)
def test_valid_utf8_round_trips(text: str) -> None:
    assert decode_utf8(text.encode(), "text") == text.removeprefix("\ufeff")


# ------------------------------------------------------------------------- writes


def _leftovers(folder: Path, keep: set[str]) -> list[str]:
    return sorted(name for name in os.listdir(folder) if name not in keep)


def _write_then_fail(path: Path, error: BaseException) -> None:
    with atomic_output(path) as stream:
        stream.write(b"new, half written")
        raise error


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path: Path) -> None:
    target = _write(tmp_path / "rules.toml", b"old content")
    with pytest.raises(RuntimeError, match="disk on fire"):
        _write_then_fail(target, RuntimeError("disk on fire"))
    assert target.read_bytes() == b"old content"
    assert _leftovers(tmp_path, {"rules.toml"}) == []


def test_a_failed_write_of_a_new_file_creates_nothing(tmp_path: Path) -> None:
    with pytest.raises(KeyboardInterrupt):
        _write_then_fail(tmp_path / "new.toml", KeyboardInterrupt())  # not an Exception: cleaned up all the same
    assert os.listdir(tmp_path) == []


def test_a_write_goes_to_a_temporary_file_until_the_block_ends(tmp_path: Path) -> None:
    target = _write(tmp_path / "out.bin", b"before")
    with atomic_output(target) as stream:
        stream.write(b"after")
        stream.flush()
        assert target.read_bytes() == b"before"
        (temporary,) = _leftovers(tmp_path, {"out.bin"})
        assert temporary.startswith(".out.bin.") and temporary.endswith(".tmp")
    assert target.read_bytes() == b"after" and os.listdir(tmp_path) == ["out.bin"]


def test_atomic_write_text_writes_utf8_as_given_and_returns_the_path(tmp_path: Path) -> None:
    path = atomic_write_text(str(tmp_path / "note.txt"), "µ = 0.5\r\nend")
    assert path == tmp_path / "note.txt" and isinstance(path, Path)
    assert path.read_bytes() == "µ = 0.5\r\nend".encode()


def test_a_directory_is_not_written_over(tmp_path: Path) -> None:
    folder = tmp_path / "folder"
    folder.mkdir()
    with pytest.raises(FileError, match="expected a regular file to replace, but found a directory") as info:
        atomic_write_text(folder, "x")
    assert info.value.path == str(folder) and folder.is_dir() and os.listdir(folder) == []


def test_a_missing_folder_is_reported_with_the_users_path(tmp_path: Path) -> None:
    target = tmp_path / "absent" / "out.toml"
    with pytest.raises(FileNotFoundError) as info:
        atomic_write_text(target, "x")
    assert info.value.filename == str(target)


def test_a_read_only_existing_file_keeps_its_mode_after_replacement(tmp_path: Path) -> None:
    target = _write(tmp_path / "ro.toml", b"old")
    target.chmod(0o444)
    atomic_write_text(target, "new")
    assert target.read_text() == "new" and stat.S_IMODE(target.stat().st_mode) == 0o444


# ------------------------------------------------------------------------- nesting_line


def _naive_nesting(text: str, limit: int) -> int | None:
    depth = 0
    for line, row in enumerate(text.split("\n"), start=1):
        for c in row:
            depth += 1 if c in "[{" else -1 if c in "]}" else 0
            if depth > limit:
                return line
    return None


@given(text=st.text(alphabet="[]{}\n x", max_size=60), limit=st.integers(0, 5))
def test_nesting_line_without_strings_counts_brackets_line_by_line(text: str, limit: int) -> None:
    assert nesting_line(text, limit=limit) == _naive_nesting(text, limit)
    assert nesting_line(text, toml=True, limit=limit) == _naive_nesting(text, limit)


def test_nesting_line_skips_strings_and_toml_comments() -> None:
    assert nesting_line('"[[[[", "\\"[[[["', limit=1) is None
    assert nesting_line("x = '[[[['  # {{{{", toml=True, limit=1) is None
    assert nesting_line("x = '[[[['", limit=1) == 1  # single quotes are not JSON strings
    assert nesting_line('x = """\n[[[[\n"""\ny = [[1]]', toml=True, limit=1) == 4  # multi-line string skipped
