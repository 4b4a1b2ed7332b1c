<?xml version="1.0"?>
<!-- A one-body pendulum: a 1 kg bob on a 1 m massless rod (a hinge at the origin), for start-up
     benchmarks: `gaitsym pendulum.xml -ST 0.001` runs 10 steps of 1e-4 s. -->
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-10"
          ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
          BMR="0" TimeLimit="2" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
          FitnessType="DistanceTravelled" DistanceTravelledBodyID="Bob" Corrections="all"/>
  <BODY ID="Bob" Mass="1" MOI="1e-4 1e-4 1e-4 0 0 0" Position="1 0 0" Quaternion="1 0 0 0"
        LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <JOINT ID="Pivot" Type="Hinge" Body1ID="World" Body2ID="Bob" HingeAnchor="World 0 0 0"
         HingeAxis="World 0 1 0"/>
</GAITSYMODE>
