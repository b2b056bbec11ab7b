"""ilab-x: the accounts' platform tokens and the outbox of results to upload.

Revision ID: 0003
Revises: 0002
"""
from alembic import op
import sqlalchemy as sa


revision = '0003'
down_revision = '0002'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('ilab_accounts',
    sa.Column('un', sa.String(length=120), nullable=False),
    sa.Column('display_name', sa.String(length=200), nullable=False),
    sa.Column('login_token', sa.String(length=1024), nullable=False),
    sa.Column('access_token', sa.String(length=1024), nullable=False),
    sa.Column('expires_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('refreshes', sa.Integer(), nullable=False),
    sa.Column('logged_in_at', sa.DateTime(timezone=True), nullable=False),
    sa.PrimaryKeyConstraint('un')
    )
    op.create_table('ilab_outbox',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('attempt_id', sa.String(length=36), nullable=False),
    sa.Column('origin_id', sa.String(length=36), nullable=False),
    sa.Column('un', sa.String(length=120), nullable=False),
    sa.Column('record', sa.JSON(), nullable=False),
    sa.Column('state', sa.String(length=16), nullable=False),
    sa.Column('tries', sa.Integer(), nullable=False),
    sa.Column('next_try_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('last_error', sa.String(length=500), nullable=True),
    sa.Column('lease_owner', sa.String(length=64), nullable=True),
    sa.Column('lease_until', sa.DateTime(timezone=True), nullable=True),
    sa.Column('created_at', sa.DateTime(timezone=True), nullable=False),
    sa.Column('data_sent_at', sa.DateTime(timezone=True), nullable=True),
    sa.Column('report_sent_at', sa.DateTime(timezone=True), nullable=True),
    sa.ForeignKeyConstraint(['attempt_id'], ['attempts.id'], ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id'),
    sa.UniqueConstraint('attempt_id'),
    sa.UniqueConstraint('origin_id')
    )
    with op.batch_alter_table('ilab_outbox', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_ilab_outbox_un'), ['un'], unique=False)
        batch_op.create_index('ix_ilab_outbox_state_next_try_at', ['state', 'next_try_at'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('ilab_outbox', schema=None) as batch_op:
        batch_op.drop_index('ix_ilab_outbox_state_next_try_at')
        batch_op.drop_index(batch_op.f('ix_ilab_outbox_un'))
    op.drop_table('ilab_outbox')
    op.drop_table('ilab_accounts')
