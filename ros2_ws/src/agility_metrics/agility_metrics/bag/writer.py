"""A rosbag2 writer (MCAP storage, CDR) on rosbags, made crash tolerant.

rosbags writes MCAP chunks of 1 MiB and the summary and metadata.yaml only at close. Here:

* schema and channel records go straight into the file (outside chunks) and are flushed, so
  a reader can decode any chunk that follows;
* chunks close every ``chunk_size`` bytes (default 64 KiB) or every ``chunk_period_s`` of
  wall time, and each closed chunk is flushed to the operating system at once.

So if the recorder is killed (SIGKILL), everything up to the last completed chunk can be
read back (:func:`agility_metrics.bag.reader.open_bag` with ``recover=True``).
"""

from __future__ import annotations

import time
from io import BytesIO
from pathlib import Path

from rosbags.interfaces import Connection
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.enums import CompressionMode
from rosbags.rosbag2.storage_mcap import McapWriter, write_channel, write_schema

from agility_metrics.bag.errors import BagError
from agility_metrics.bag.types import msgdef

CHUNK_SIZE = 64 * 1024
CHUNK_PERIOD_S = 1.0


class _FlushingMcapWriter(McapWriter):
    """rosbags' MCAP storage with small, flushed chunks and top-level schemas/channels."""

    chunk_size = CHUNK_SIZE
    chunk_period_s = CHUNK_PERIOD_S

    def __init__(self, path: Path, compression: CompressionMode) -> None:
        super().__init__(path, compression)
        self.bio.flush()
        self._chunk_opened = time.monotonic()

    def add_msgtype(self, connection: Connection) -> None:
        real, self.chunk.bio = self.chunk.bio, BytesIO()  # rosbags writes it into the chunk
        try:
            super().add_msgtype(connection)
        finally:
            self.chunk.bio = real
        write_schema(self.bio, self.schemas[-1])
        self.bio.flush()

    def add_connection(self, connection: Connection, offered_qos_profiles: str) -> None:
        real, self.chunk.bio = self.chunk.bio, BytesIO()
        try:
            super().add_connection(connection, offered_qos_profiles)
        finally:
            self.chunk.bio = real
        write_channel(self.bio, self.channels[-1], self.schemas)
        self.bio.flush()

    def close_chunk(self) -> None:
        super().close_chunk()
        self.bio.flush()
        self._chunk_opened = time.monotonic()

    def write(self, connection: Connection, timestamp: int, data: bytes | memoryview) -> None:
        super().write(connection, timestamp, data)
        if self.chunk.bio.tell() > self.chunk_size:
            self.close_chunk()
        else:
            self.close_stale()

    def close_stale(self) -> None:
        """Close the open chunk if it holds messages older than ``chunk_period_s``."""
        if self.chunk.bio.tell() and time.monotonic() - self._chunk_opened > self.chunk_period_s:
            self.close_chunk()
        elif not self.chunk.bio.tell():
            self._chunk_opened = time.monotonic()


class _Writer(Writer):
    STORAGE_PLUGINS = {StoragePlugin.MCAP: _FlushingMcapWriter}


class BagWriter:
    """Write raw CDR messages of known types to a new rosbag2 directory (MCAP storage)."""

    def __init__(self, path: str | Path, chunk_size: int = CHUNK_SIZE,
                 chunk_period_s: float = CHUNK_PERIOD_S) -> None:
        self.path = Path(path)
        if self.path.exists():
            raise BagError(self.path, "exists already; give a new bag directory")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        _FlushingMcapWriter.chunk_size = int(chunk_size)
        _FlushingMcapWriter.chunk_period_s = float(chunk_period_s)
        self._writer = _Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        self.connections: dict[str, Connection] = {}
        self.counts: dict[str, int] = {}

    def add_topic(self, topic: str, msgtype: str) -> None:
        """Register a topic; its type's full definition is embedded in the bag."""
        text, rihs01 = msgdef(msgtype)
        self.connections[topic] = self._writer.add_connection(topic, msgtype, msgdef=text,
                                                              rihs01=rihs01)
        self.counts[topic] = 0

    def write(self, topic: str, timestamp_ns: int, data: bytes) -> None:
        self._writer.write(self.connections[topic], int(timestamp_ns), data)
        self.counts[topic] += 1

    def close_stale_chunk(self) -> None:
        """Close the open chunk if it is older than ``chunk_period_s`` (call periodically)."""
        storage = self._writer.storage
        if storage is not None:
            storage.close_stale()

    def set_custom_data(self, key: str, value: str) -> None:
        """A metadata.yaml custom_data entry (rosbag2 format version 9)."""
        self._writer.set_custom_data(key, value)

    def close(self) -> None:
        """Write the remaining chunk, the MCAP summary and metadata.yaml."""
        self._writer.close()

    def abort(self) -> None:
        self._writer.abort()
