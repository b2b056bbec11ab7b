"""API errors: one shape for every refusal, ``{"errors": [{code, field, message, message_en}]}``."""
from __future__ import annotations

from typing import Any


class ApiError(Exception):
    """A refusal with an HTTP status, a code, and messages in zh-CN and English."""

    def __init__(self, status: int, code: str, message: str, message_en: str, field: str = "",
                 **extra: Any) -> None:
        super().__init__(message_en)
        self.status = status
        self.error = {"code": code, "field": field, "message": message, "message_en": message_en, **extra}
        self.errors = [self.error]

    def body(self) -> dict[str, Any]:
        return {"errors": self.errors}


def field_errors(errors: list[dict[str, Any]]) -> ApiError:
    """422 with the engine's SPEC §2.12 errors as they are (each with its own field and messages)."""
    err = ApiError(422, errors[0]["code"], errors[0]["message"], errors[0]["message_en"], field=errors[0]["field"])
    err.errors = list(errors)
    return err


def not_found(what_zh: str, what_en: str, value: str, field: str = "") -> ApiError:
    return ApiError(404, "E_NOT_FOUND", f"{what_zh}“{value}”不存在。", f"{what_en} {value!r} does not exist.",
                    field=field)


def forbidden(what_zh: str, what_en: str, header: str) -> ApiError:
    return ApiError(403, "E_FORBIDDEN", f"{what_zh}不正确或缺失（请求头 {header}）。",
                    f"the {what_en} is wrong or missing (header {header}).", field=header)
