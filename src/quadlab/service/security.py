"""Tokens, short codes and passwords: secrets are shown once and stored only as SHA-256 digests
(tokens, session ids, claim codes) or Argon2id hashes (passwords)."""
from __future__ import annotations

import hashlib
import hmac
import secrets

CODE_ALPHABET = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"  # no 0/O, 1/I


def new_token() -> str:
    return secrets.token_urlsafe(24)


def digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def token_matches(token: str | None, stored_digest: str) -> bool:
    return token is not None and hmac.compare_digest(digest(token), stored_digest)


def new_code(length: int) -> str:
    return "".join(secrets.choice(CODE_ALPHABET) for _ in range(length))


def new_seed() -> int:
    return secrets.randbits(62)


# --- passwords (Argon2id, argon2-cffi's RFC 9106 low-memory profile) -----------------------------

_HASHER = None


def _hasher():
    global _HASHER
    if _HASHER is None:
        from argon2 import PasswordHasher
        from argon2.profiles import RFC_9106_LOW_MEMORY

        _HASHER = PasswordHasher.from_parameters(RFC_9106_LOW_MEMORY)  # Argon2id, t=3, m=64 MiB, p=4
    return _HASHER


def use_password_parameters(time_cost: int, memory_kib: int, parallelism: int = 1) -> None:
    """Argon2id with other cost parameters (the tests use a cheap set; production keeps RFC 9106's)."""
    global _HASHER
    from argon2 import PasswordHasher

    _HASHER = PasswordHasher(time_cost=time_cost, memory_cost=memory_kib, parallelism=parallelism)
    _DUMMY.clear()


def hash_password(password: str) -> str:
    """The Argon2id hash of ``password`` (PHC string, salt included)."""
    return _hasher().hash(password)


def verify_password(stored: str | None, password: str) -> bool:
    """Whether ``password`` matches ``stored``; a missing hash is checked against a dummy (same time)."""
    from argon2.exceptions import InvalidHashError, VerificationError

    try:
        return _hasher().verify(stored or _dummy_hash(), password) and stored is not None
    except (VerificationError, InvalidHashError):
        return False


_DUMMY: list[str] = []


def _dummy_hash() -> str:
    if not _DUMMY:
        _DUMMY.append(hash_password(secrets.token_urlsafe(16)))
    return _DUMMY[0]


def csrf_for(session_id: str) -> str:
    """The CSRF token of a session: derived from its secret id, so nothing more is stored."""
    return hashlib.sha256(b"quadlab-csrf:" + session_id.encode("utf-8")).hexdigest()[:43]
