<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.452062214068594">
    <lrf orientation="5" range="246" threshold="98" />
    <horizontal>
      <sub>
        <sin>
          <time />
        </sin>
        <const value="0.14033475255247962" />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time />
          <sin>
            <adf />
          </sin>
        </sub>
      </sin>
    </vertical>
  </genome>
</genomes>
