"""Question bank and grading (SPEC §4.26): pure, per-attempt variants, answer keys computed by the engine."""
from quadlab.assessment.bank import BANK, BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, Question
from quadlab.assessment.context import KeyUnavailable
from quadlab.assessment.grading import POINTS_PER_QUESTION, QUESTIONS_PER_ATTEMPT, grade, tolerance
from quadlab.assessment.selection import choice_key, option_order, parameters, present, reference_value, select_questions

__all__ = [
    "BANK", "BY_ID", "KNOWLEDGE_POINTS", "QUESTION_STEPS", "KeyUnavailable", "Question", "reference_value",
    "POINTS_PER_QUESTION", "QUESTIONS_PER_ATTEMPT", "grade", "tolerance",
    "choice_key", "option_order", "parameters", "present", "select_questions",
]
