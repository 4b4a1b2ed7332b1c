<?xml version="1.0"?>
<!-- Written by hand: the two-body model that tst_gui's modelBuiltThroughDialogsRunsLikeTheHandWrittenOne
     builds from File > New through the dialogs. Same values, its own layout. -->
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL AllowInternalCollisions="false" BMR="0" CFM="1e-10" ContactMaxCorrectingVel="100"
          ContactSurfaceLayer="0.001" ERP="0.2" FitnessType="DistanceTravelled"
          GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" MechanicalEnergyLimit="0"
          MetabolicEnergyLimit="0" TimeLimit="3" Corrections="all"
          DistanceTravelledBodyID="Thigh"/>
  <ENVIRONMENT Plane="0 0 1 0"/>
  <INTERFACE TrackBodyID="Thigh"/>

  <BODY ID="Thigh" Mass="2" MOI="0.02 0.02 0.005 0 0 0" Position="0 0 0.8" Quaternion="1 0 0 0"
        LinearVelocity="0.5 0 0" AngularVelocity="0 0 0" Density="-1" Scale="1" Offset="0 0 0"/>
  <BODY ID="Shank" Mass="1" MOI="0.01 0.01 0.002 0 0 0" Position="0 0 0.35" Quaternion="1 0 0 0"
        LinearVelocity="0.5 0 0" AngularVelocity="0 0 0" Density="-1" Scale="1" Offset="0 0 0"/>

  <JOINT ID="Knee" Type="Hinge" Body1ID="Thigh" Body2ID="Shank" HingeAnchor="0 0 0.575"
         HingeAxis="0 1 0" StartAngleReference="0" ParamLoStop="-2" ParamHiStop="0.2"/>

  <GEOM ID="Foot" Type="Sphere" BodyID="Shank" Position="0 0 0.15" Quaternion="1 0 0 0"
        Radius="0.05" Mu="1" ContactSoftERP="0.2" ContactSoftCFM="1e-8"/>

  <MUSCLE ID="Extensor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Thigh"
          Origin="0.05 0 0.7" InsertionBodyID="Shank" Insertion="0.05 0 0.45" PCA="0.001"
          FibreLength="0.1" ForcePerUnitArea="300000" VMaxFactor="8.4" ActivationK="0.17"/>

  <DRIVER ID="ExtensorDriver" Type="Cyclic" TargetID="Extensor"
          DurationValuePairs="0.1 1 0.1 0"/>
</GAITSYMODE>
