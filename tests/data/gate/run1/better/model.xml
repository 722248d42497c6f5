<mujoco model="gate-fixture"/>
