"""Classes of a teacher: settings checked by the engine, policies, join code, roster, enrolment, claims."""
from __future__ import annotations

import csv
import io
from datetime import datetime
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from quadlab.assessment import steps as S
from quadlab.assessment.grading import DEFAULT_REL_TOL
from quadlab.engine.fields import BY_PATH
from quadlab.engine.inputs import validate
from quadlab.service import accounts
from quadlab.service.accounts import aware, iso
from quadlab.service.errors import ApiError, field_errors, not_found
from quadlab.service.models import Attempt, SchoolClass, User, utcnow
from quadlab.service.security import digest, hash_password, new_code

RELEASE_POLICIES = ("after_each_question", "after_finish", "after_release")
COUNTING = ("first_completed", "best", "last")
DEFAULT_S_REF = BY_PATH["s_ref"].default  # SPEC §2.11
DEFAULT_GRADED_DT_S = 0.01  # SPEC §4.18
MAX_ROSTER_ROWS = 2000

# The extreme leg designs of SPEC §2.6: H and h_max depend on L1, L2, so a teacher's value is
# accepted when it is valid for at least one student design (SPEC §2.11's ranges, by the engine).
_L1, _L2 = BY_PATH["legs.L1_mm"], BY_PATH["legs.L2_mm"]
_LEG_EXTREMES = ((_L1.lo, _L2.lo), (_L1.hi, _L2.hi))  # (L1, L2) [mm]: both shortest, both longest


def check_teacher_settings(settings: dict[str, Any]) -> None:
    """Validate a class's settings with the engine's own rules (SPEC §2.11) so that the class can
    always be graded: each value in range, ``graded_dt_s`` a Δt the engine accepts for the locked
    (or default) gait, and a locked ``dt_s`` equal to it. 422 with ``settings.…`` fields."""
    graded = settings.get("graded_dt_s", DEFAULT_GRADED_DT_S)
    if "dt_s" in settings and "graded_dt_s" in settings and settings["dt_s"] != graded:
        raise ApiError(422, "E_RANGE", f"字段 settings.dt_s = {settings['dt_s']}：锁定的 Δt 必须等于计分 Δt "
                       f"graded_dt_s = {graded} s，否则没有一次运行能计分。",
                       f"field settings.dt_s = {settings['dt_s']}: a locked Δt must equal the graded Δt "
                       f"graded_dt_s = {graded} s, else no run could count.", field="settings.dt_s")
    if "dt_s" in settings and "graded_dt_s" not in settings and settings["dt_s"] != DEFAULT_GRADED_DT_S:
        raise ApiError(422, "E_RANGE", f"字段 settings.dt_s = {settings['dt_s']}：锁定的 Δt 必须等于计分 Δt "
                       f"{DEFAULT_GRADED_DT_S} s（或同时设置 graded_dt_s）。",
                       f"field settings.dt_s = {settings['dt_s']}: a locked Δt must equal the graded Δt "
                       f"{DEFAULT_GRADED_DT_S} s (or set graded_dt_s to the same value).", field="settings.dt_s")
    keep = ("gait.", "dt_s", "s_ref")
    teacher = {k: v for k, v in settings.items() if k in ("gait", "s_ref")}
    teacher["dt_s"] = settings.get("dt_s", graded)
    errors_by_legs = []
    for L1, L2 in _LEG_EXTREMES:
        doc = S.assemble({3: {"frame": {"material": "aluminium_alloy"}},
                          4: {"layout": {"2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel"}},
                          5: {"legs": {"material": "titanium_alloy", "L1_mm": L1, "L2_mm": L2}}}, teacher)
        result = validate(doc)
        errors_by_legs.append([e for e in result if e["field"].startswith(keep)] if isinstance(result, list) else [])
    if all(errors_by_legs):
        errors = []
        for e in errors_by_legs[0]:
            name = "graded_dt_s" if e["field"] == "dt_s" and "dt_s" not in settings else e["field"]
            errors.append({**e, "field": f"settings.{name}"})
        raise field_errors(errors)


def effective_settings(cls: SchoolClass | None) -> dict[str, Any]:
    """The values that apply to an attempt (the class's, else SPEC's defaults) and the locked keys."""
    s = dict(cls.settings or {}) if cls else {}
    locked = [f"gait.{k}" for k in sorted((s.get("gait") or {}))] + [k for k in ("dt_s",) if k in s]
    return {"s_ref": float(s.get("s_ref", DEFAULT_S_REF)), "rel_tol": float(s.get("rel_tol", DEFAULT_REL_TOL)),
            "graded_dt_s": float(s.get("graded_dt_s", DEFAULT_GRADED_DT_S)), "locked": locked}


def _check_policies(values: dict[str, Any], cls: SchoolClass | None) -> None:
    if "release_policy" in values and values["release_policy"] not in RELEASE_POLICIES:
        raise ApiError(422, "E_RANGE", f"字段 release_policy = {values['release_policy']!r}：允许 "
                       f"{', '.join(RELEASE_POLICIES)}。", f"field release_policy = {values['release_policy']!r}: "
                       f"allowed {', '.join(RELEASE_POLICIES)}.", field="release_policy")
    if "counting" in values and values["counting"] not in COUNTING:
        raise ApiError(422, "E_RANGE", f"字段 counting = {values['counting']!r}：允许 {', '.join(COUNTING)}。",
                       f"field counting = {values['counting']!r}: allowed {', '.join(COUNTING)}.", field="counting")
    opens = aware(values["opens_at"]) if "opens_at" in values else aware(cls.opens_at if cls else None)
    closes = aware(values["closes_at"]) if "closes_at" in values else aware(cls.closes_at if cls else None)
    if opens is not None and closes is not None and not opens < closes:
        raise ApiError(422, "E_RANGE", f"字段 closes_at = {closes.isoformat()}：必须晚于 opens_at = {opens.isoformat()}。",
                       f"field closes_at = {closes.isoformat()}: must be after opens_at = {opens.isoformat()}.",
                       field="closes_at")


def class_view(db: Session, cls: SchoolClass) -> dict[str, Any]:
    students = db.scalar(select(func.count()).select_from(User).where(User.class_id == cls.id)) or 0
    return {"code": cls.code, "name": cls.name, "teacher": cls.owner.username, "teacher_name": cls.owner.display_name,
            "join_code": cls.join_code, "enrolment_open": cls.enrolment_open, "settings": dict(cls.settings or {}),
            "effective_settings": effective_settings(cls), "release_policy": cls.release_policy,
            "released_at": iso(cls.released_at), "released": accounts.class_released(cls),
            "opens_at": iso(cls.opens_at), "closes_at": iso(cls.closes_at), "max_attempts": cls.max_attempts,
            "counting": cls.counting, "students": students, "created_at": iso(cls.created_at)}


_POLICY_KEYS = ("release_policy", "opens_at", "closes_at", "max_attempts", "counting", "enrolment_open")


def create_class(db: Session, owner: User, name: str, settings: dict[str, Any], values: dict[str, Any]) -> SchoolClass:
    """A new class of ``owner`` (one transaction, audited)."""
    check_teacher_settings(settings)
    _check_policies(values, None)
    for _ in range(20):
        cls = SchoolClass(code=new_code(6), name=name, owner_id=owner.id, join_code=new_code(8), settings=settings,
                          release_policy=values.get("release_policy") or "after_release",
                          counting=values.get("counting") or "best",
                          enrolment_open=values.get("enrolment_open", True) is not False,
                          opens_at=values.get("opens_at"), closes_at=values.get("closes_at"),
                          max_attempts=values.get("max_attempts"))
        db.add(cls)
        try:
            db.flush()
        except IntegrityError:  # pragma: no cover - code collision
            db.rollback()
            continue
        accounts.audit(db, owner, "class.create", cls, cls.code, {"name": name, "settings": settings,
                                                                 **{k: _plain(v) for k, v in values.items()}})
        db.commit()
        return cls
    raise RuntimeError("could not allocate a class code")  # pragma: no cover


def _plain(v: Any) -> Any:
    return iso(v) if isinstance(v, datetime) else v


def update_class(db: Session, actor: User, cls: SchoolClass, changes: dict[str, Any]) -> SchoolClass:
    """Change name, settings or policies (one transaction, audited with old and new values)."""
    if "settings" in changes:
        check_teacher_settings(changes["settings"] or {})
    _check_policies(changes, cls)
    before, after = {}, {}
    for key, value in changes.items():
        old = getattr(cls, key)
        if key == "settings":
            value = value or {}
        if _plain(old) != _plain(value):
            before[key], after[key] = _plain(old), _plain(value)
            setattr(cls, key, value)
    if after:
        accounts.audit(db, actor, "class.update", cls, cls.code, {"before": before, "after": after})
    db.commit()
    return cls


def release(db: Session, actor: User, cls: SchoolClass) -> SchoolClass:
    if cls.released_at is None:
        cls.released_at = utcnow()
    accounts.audit(db, actor, "class.release", cls, cls.code, {"released_at": iso(cls.released_at)})
    db.commit()
    return cls


def new_join_code(db: Session, actor: User, cls: SchoolClass) -> SchoolClass:
    cls.join_code = new_code(8)
    accounts.audit(db, actor, "class.join_code", cls, cls.code)
    db.commit()
    return cls


def class_by_join_code(db: Session, join_code: Any) -> SchoolClass:
    code = join_code.strip().upper() if isinstance(join_code, str) else ""
    cls = db.scalar(select(SchoolClass).where(SchoolClass.join_code == code)) if code else None
    if cls is None:
        raise not_found("加入代码", "join code", str(join_code)[:20], field="join_code")
    return cls


# --- students -------------------------------------------------------------------------------------

def students(db: Session, cls: SchoolClass) -> list[dict[str, Any]]:
    counts = dict(db.execute(select(Attempt.user_id, func.count()).where(Attempt.class_id == cls.id)
                             .group_by(Attempt.user_id)).all())
    rows = db.scalars(select(User).where(User.class_id == cls.id).order_by(User.student_number)).all()
    return [{"student_number": u.student_number, "name": u.display_name, "username": u.username,
             "claimed": u.password_hash is not None, "disabled": u.disabled, "attempts": counts.get(u.id, 0),
             "created_at": iso(u.created_at)} for u in rows]


def parse_roster(content_type: str, raw: bytes) -> list[dict[str, Any]]:
    """Roster rows from ``text/csv`` (number, name; an optional header) or JSON ``{"students": […]}``."""
    import orjson

    if content_type.startswith("text/csv"):
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise ApiError(422, "E_ROSTER", "名单不是 UTF-8 编码的 CSV。", "the roster is not UTF-8 CSV.",
                           field="students") from None
        rows = [r for r in csv.reader(io.StringIO(text)) if any(c.strip() for c in r)]
        if rows and [c.strip().lower() for c in rows[0][:2]] in (["student_number", "name"], ["学号", "姓名"]):
            rows = rows[1:]
        return [{"student_number": (r[0] if r else ""), "name": (r[1] if len(r) > 1 else "")} for r in rows]
    try:
        doc = orjson.loads(raw)
    except orjson.JSONDecodeError:
        doc = None
    if not isinstance(doc, dict) or not isinstance(doc.get("students"), list):
        raise ApiError(422, "E_ROSTER", "名单须为 text/csv（学号,姓名）或 JSON {\"students\": [{student_number, name}]}。",
                       "the roster must be text/csv (student number, name) or JSON "
                       "{\"students\": [{student_number, name}]}.", field="students")
    return [r if isinstance(r, dict) else {} for r in doc["students"]]


def import_roster(db: Session, actor: User, cls: SchoolClass, rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Validate every row first (422 ``E_ROSTER`` lists all bad rows), then create accounts without a
    password, each with a one-time claim code shown only here (one transaction, audited)."""
    if len(rows) > MAX_ROSTER_ROWS:
        raise ApiError(422, "E_ROSTER", f"名单至多 {MAX_ROSTER_ROWS} 行（给出 {len(rows)} 行）。",
                       f"a roster has at most {MAX_ROSTER_ROWS} rows ({len(rows)} given).", field="students")
    errors, clean, seen = [], [], set()
    for i, r in enumerate(rows):
        try:
            number = accounts.check_student_number(r.get("student_number"), f"students[{i}].student_number")
            name = accounts.check_name(r.get("name"), f"students[{i}].name")
        except ApiError as exc:
            errors.append({**exc.error, "code": "E_ROSTER"})
            continue
        if number in seen:
            errors.append({"code": "E_ROSTER", "field": f"students[{i}].student_number",
                           "message": f"学号 {number} 在名单中重复。", "message_en": f"student number {number} is repeated."})
            continue
        seen.add(number)
        clean.append((number, name))
    if errors:
        err = ApiError(422, "E_ROSTER", errors[0]["message"], errors[0]["message_en"], field=errors[0]["field"])
        err.errors = errors
        raise err
    existing = set(db.scalars(select(User.student_number).where(User.class_id == cls.id)).all())
    out = []
    for number, name in clean:
        if number in existing:
            out.append({"student_number": number, "name": name, "status": "exists", "claim_code": None})
            continue
        code = new_code(10)
        db.add(User(username=accounts.student_username(number, cls.code), role="student", display_name=name,
                    password_hash=None, class_id=cls.id, student_number=number, claim_code_hash=digest(code)))
        out.append({"student_number": number, "name": name, "status": "created", "claim_code": code})
    accounts.audit(db, actor, "roster.import", cls, cls.code,
                   {"created": sum(r["status"] == "created" for r in out), "existing": sum(r["status"] == "exists" for r in out)})
    db.commit()
    return out


def student_of(db: Session, cls: SchoolClass, student_number: str) -> User:
    user = db.scalar(select(User).where(User.class_id == cls.id, User.student_number == student_number.strip()))
    if user is None:
        raise not_found("本班学号", "student number of this class", student_number, field="student_number")
    return user


def reset_student_password(db: Session, actor: User, cls: SchoolClass, student_number: str) -> str:
    """Clear the student's password, revoke their sessions, and hand out a new claim code."""
    user = student_of(db, cls, student_number)
    code = new_code(10)
    user.password_hash = None
    user.claim_code_hash = digest(code)
    accounts.revoke_sessions(db, user.id)
    accounts.audit(db, actor, "student.password_reset", cls, user.username)
    db.commit()
    return code


def enrol(db: Session, join_code: Any, student_number: Any, name: Any, password: Any) -> User:
    """A new student account in the class of ``join_code`` (one transaction)."""
    cls = class_by_join_code(db, join_code)
    number = accounts.check_student_number(student_number)
    display = accounts.check_name(name)
    accounts.check_password(password)
    if not cls.enrolment_open:
        raise ApiError(403, "E_ENROLMENT_CLOSED", "该班级已关闭自助加入，请向教师索取认领码。",
                       "enrolment in this class is closed; ask the teacher for a claim code.", field="join_code")
    if db.scalar(select(User.id).where(User.class_id == cls.id, User.student_number == number)) is not None:
        raise _number_taken(number)
    user = User(username=accounts.student_username(number, cls.code), role="student", display_name=display,
                password_hash=hash_password(password), class_id=cls.id, student_number=number)
    db.add(user)
    try:
        db.commit()
    except IntegrityError:  # a concurrent enrolment of the same number won
        db.rollback()
        raise _number_taken(number) from None
    return user


def _number_taken(number: str) -> ApiError:
    return ApiError(409, "E_EXISTS", f"学号 {number} 在本班已有账号（名单中的学生请用认领码认领）。",
                    f"student number {number} already has an account in this class (a roster row is claimed "
                    "with its claim code).", field="student_number")


def claim(db: Session, join_code: Any, student_number: Any, claim_code: Any, password: Any, address: str) -> User:
    """Set the password of a roster row (or a reset account) with its one-time claim code; throttled."""
    cls = class_by_join_code(db, join_code)
    number = accounts.check_student_number(student_number)
    accounts.check_password(password)
    name = accounts.student_username(number, cls.code)
    accounts.check_throttle(db, name, address)
    user = db.scalar(select(User).where(User.class_id == cls.id, User.student_number == number))
    code = claim_code.strip().upper() if isinstance(claim_code, str) else ""
    if user is None or user.claim_code_hash is None or digest(code) != user.claim_code_hash:
        accounts.record_failure(db, name, address)
        raise ApiError(403, "E_CLAIM", "学号或认领码不正确，或认领码已用过。",
                       "wrong student number or claim code, or the code was used already.", field="claim_code")
    user.password_hash = hash_password(password)
    user.claim_code_hash = None
    db.commit()
    return user
